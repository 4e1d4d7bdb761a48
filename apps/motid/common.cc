#include "common.h"

#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <iostream>
#include <stdexcept>
#include <vector>

#include <CLI/CLI.hpp>

#include "version.h"

namespace motid::app {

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

void CheckSize(const VectorX& values, int expected, std::string_view what,
               std::string_view reason) {
  if (values.size() == expected) return;
  throw Error(std::string(what) + ": expected " + std::to_string(expected) + " values (" +
              std::string(reason) + "), got " + std::to_string(values.size()));
}

// ---- settings that are options and config keys alike ----

std::string OptionName(std::string_view key) {
  std::string name = "--" + std::string(key);
  std::replace(name.begin(), name.end(), '_', '-');
  return name;
}

std::vector<std::pair<std::string, std::pair<std::string, std::string>>> StateKeys() {
  const std::string list = " (nv comma-separated numbers; default zeros)";
  return {{"q", {"LIST", "joint coordinates q" + list}},
          {"qd", {"LIST", "joint velocities qd" + list}},
          {"qdd", {"LIST", "joint accelerations qdd" + list}}};
}

void KeyOptions::Add(
    CLI::App* command,
    const std::vector<std::pair<std::string, std::pair<std::string, std::string>>>& keys) {
  for (const auto& [key, help] : keys) {
    this->keys.push_back(key);
    options[key] =
        command->add_option(OptionName(key), values[key], help.second)->type_name(help.first);
  }
}

Settings::Settings(const std::string& config_path, const KeyOptions& options) : options_(options) {
  if (config_path.empty()) return;
  config_ = Config::Load(config_path);
  std::vector<std::string_view> keys;
  for (const std::string& key : options.keys) keys.push_back(key);
  config_->Keys(config_->root(), "", keys);
}

std::optional<std::string> Settings::Text(const std::string& key, std::string* what) const {
  if (*options_.options.at(key)) {
    *what = OptionName(key);
    return options_.values.at(key);
  }
  if (config_ && config_->Has(key)) {
    *what = config_->Where(config_->root()[key], key);
    return config_->GetString(key);
  }
  return std::nullopt;
}

std::optional<double> Settings::Number(const std::string& key, std::string* what) const {
  const std::optional<std::string> text = Text(key, what);
  if (!text) return std::nullopt;
  return ParseNumber(*text, *what);
}

std::optional<VectorX> Settings::List(const std::string& key, std::string* what) const {
  if (*options_.options.at(key)) {
    *what = OptionName(key);
    return ParseNumberList(options_.values.at(key), *what);
  }
  if (config_ && config_->Has(key)) {
    *what = config_->Where(config_->root()[key], key);
    return config_->GetNumberList(key);
  }
  return std::nullopt;
}

std::optional<std::vector<std::string>> Settings::Names(const std::string& key,
                                                        std::string* what) const {
  std::vector<std::string> names;
  const auto split = [&](const std::string& text) {
    std::size_t start = 0;
    for (;;) {
      const std::size_t comma = text.find(',', start);
      std::string item = text.substr(start, comma == std::string::npos ? comma : comma - start);
      item.erase(0, item.find_first_not_of(" \t"));
      item.erase(item.find_last_not_of(" \t") + 1);
      if (item.empty()) throw Error(*what + ": empty name in '" + text + "'");
      names.push_back(item);
      if (comma == std::string::npos) break;
      start = comma + 1;
    }
  };
  if (*options_.options.at(key)) {
    *what = OptionName(key);
    split(options_.values.at(key));
    return names;
  }
  if (!config_ || !config_->Has(key)) return std::nullopt;
  const YAML::Node node = config_->root()[key];
  *what = config_->Where(node, key);
  if (node.IsScalar()) {
    split(node.Scalar());
  } else if (node.IsSequence()) {
    for (std::size_t i = 0; i < node.size(); ++i) {
      if (!node[i].IsScalar())
        throw Error(config_->Where(node[i], key + "[" + std::to_string(i) + "]") +
                    ": expected a column name");
      names.push_back(node[i].Scalar());
    }
  } else {
    throw Error(*what + ": expected a list of column names");
  }
  return names;
}

VectorX Settings::State(const std::string& key, int size, const std::string& reason) const {
  std::string what;
  const std::optional<VectorX> v = List(key, &what);
  if (!v) return VectorX::Zero(size);
  CheckSize(*v, size, what, reason);
  return *v;
}

// ---- results ----

void WriteCommandMembers(std::string_view subcommand, JsonWriter* json) {
  json->Member("command", subcommand);
  json->Member("version", kVersion);
}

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
