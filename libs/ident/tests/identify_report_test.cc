// The CSV tables of an identification report: quoting and shortest round-trip numbers.
#include "motid/ident/identify_report.h"

#include <sstream>

#include <gtest/gtest.h>

namespace motid {
namespace {

IdentifyFromLogsResult TwoParameters() {
  IdentifyFromLogsResult r;
  r.base.independent = {0, 2};
  r.base.expressions = {"m1", "Ixx2 + \"c\""};
  r.base.standard_names = {"m1", "mx1", "Ixx2"};
  r.beta = (VectorX(2) << 1.5, -0.1).finished();
  r.least_squares.std_dev = (VectorX(2) << 0.25, 1e-3).finished();
  r.least_squares.relative_std_percent = (VectorX(2) << 100.0 / 6.0, 1.0).finished();
  r.num_standard_parameters = 3;
  r.consistent.phi = (VectorX(3) << 1.5, 0.0, 0.3).finished();
  r.prior = (VectorX(3) << 1.0, 0.1, 0.2).finished();
  return r;
}

TEST(IdentifyReport, ParameterTablesQuoteExpressionsAndRoundTripNumbers) {
  const IdentifyFromLogsResult r = TwoParameters();
  EXPECT_EQ(BaseParametersCsv(r),
            "index,expression,value,std_dev,relative_std_percent\n"
            "1,\"m1\",1.5,0.25,16.666666666666668\n"
            "2,\"Ixx2 + \"\"c\"\"\",-0.1,0.001,1\n");
  EXPECT_EQ(StandardParametersCsv(r), "name,value,prior\nm1,1.5,1\nmx1,0,0.1\nIxx2,0.3,0.2\n");
}

}  // namespace
}  // namespace motid
