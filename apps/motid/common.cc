#include "common.h"

#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <iostream>
#include <stdexcept>
#include <vector>

#include <CLI/CLI.hpp>

namespace motid::app {

namespace {

std::string_view Trim(std::string_view s) {
  const auto blank = [](char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; };
  while (!s.empty() && blank(s.front())) s.remove_prefix(1);
  while (!s.empty() && blank(s.back())) s.remove_suffix(1);
  return s;
}

}  // namespace

void AddCommonOptions(CLI::App* command, CommonOptions* options) {
  command
      ->add_option("config", options->config_path,
                   "YAML config file; options given on the command line take precedence")
      ->type_name("CONFIG.yaml");
  command->add_option("--out", options->out_dir, "write the results into this folder")
      ->type_name("DIR");
}

void Progress(std::string_view subcommand, std::string_view message) {
  std::cerr << "motid " << subcommand << ": " << message << '\n';
}

double ParseNumber(std::string_view text, std::string_view what) {
  const std::string_view t = Trim(text);
  std::string_view digits = t;
  if (!digits.empty() && digits.front() == '+') digits.remove_prefix(1);
  double value = 0.0;
  const char* end = digits.data() + digits.size();
  const auto [ptr, ec] = std::from_chars(digits.data(), end, value);
  if (digits.empty() || ptr != end || (ec != std::errc() && ec != std::errc::result_out_of_range))
    throw Error(std::string(what) + ": '" + std::string(t) + "' is not a number");
  if (ec == std::errc::result_out_of_range)
    throw Error(std::string(what) + ": '" + std::string(t) + "' is out of the range of a double");
  if (!std::isfinite(value))
    throw Error(std::string(what) + ": '" + std::string(t) + "' is not a finite number");
  return value;
}

VectorX ParseNumberList(std::string_view text, std::string_view what) {
  std::vector<double> values;
  if (!Trim(text).empty()) {
    std::size_t start = 0;
    for (int item = 0;; ++item) {
      const std::size_t comma = text.find(',', start);
      const std::string_view part = text.substr(
          start, comma == std::string_view::npos ? std::string_view::npos : comma - start);
      values.push_back(ParseNumber(part, std::string(what) + " item " + std::to_string(item + 1)));
      if (comma == std::string_view::npos) break;
      start = comma + 1;
    }
  }
  return Eigen::Map<const VectorX>(values.data(), static_cast<Eigen::Index>(values.size()));
}

void CheckSize(const VectorX& values, int expected, std::string_view what,
               std::string_view reason) {
  if (values.size() == expected) return;
  throw Error(std::string(what) + ": expected " + std::to_string(expected) + " values (" +
              std::string(reason) + "), got " + std::to_string(values.size()));
}

// ---- results ----

void PrepareOutputDirectory(const std::filesystem::path& dir, std::string_view what) {
  const std::string where = std::string(what).append(": '").append(dir.string()).append("'");
  std::error_code ec;
  if (std::filesystem::exists(dir, ec) && !std::filesystem::is_directory(dir, ec))
    throw Error(where + " exists and is not a folder");
  std::filesystem::create_directories(dir, ec);
  if (ec) throw Error(where + ": cannot create the folder: " + ec.message());
  // Checked before any work, so that no result is computed only to be lost.
  if (::access(dir.c_str(), W_OK | X_OK) != 0)
    throw Error(where + ": cannot write into the folder: " + std::strerror(errno));
}

}  // namespace motid::app
