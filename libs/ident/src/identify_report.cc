#include "motid/ident/identify_report.h"

#include <sstream>

#include "motid/core/format.h"

namespace motid {

namespace {

std::string Quote(const std::string& s) {
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

}  // namespace

std::string BaseParametersCsv(const IdentifyFromLogsResult& id) {
  const LeastSquaresResult& ls = id.least_squares;
  std::ostringstream b;
  b << "index,expression,value,std_dev,relative_std_percent\n";
  for (int k = 0; k < id.base.rank(); ++k)
    b << k + 1 << "," << Quote(id.base.expressions[k]) << "," << FormatShortest(id.beta[k]) << ","
      << FormatShortest(ls.std_dev[k]) << "," << FormatShortest(ls.relative_std_percent[k]) << "\n";
  return b.str();
}

std::string StandardParametersCsv(const IdentifyFromLogsResult& id) {
  std::ostringstream s;
  s << "name,value,prior\n";
  for (int c = 0; c < id.num_standard_parameters; ++c)
    s << id.base.standard_names[c] << "," << FormatShortest(id.consistent.phi[c]) << ","
      << FormatShortest(id.prior[c]) << "\n";
  return s.str();
}

}  // namespace motid
