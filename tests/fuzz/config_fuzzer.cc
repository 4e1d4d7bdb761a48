// Fuzzes the config layer of the motid command: Config::Load (YAML, repeated keys, aliases) and
// the request readers of excite, optimize, calibrate and dynamics on top of it. Every input must
// give a request or throw motid::Error (never crash, hang or throw anything else).
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include "calibrate_config.h"
#include "config.h"
#include "dynamics_config.h"
#include "excite_config.h"
#include "motid/core/error.h"
#include "optimize_config.h"

namespace {

// One file per fuzzing process, rewritten for every input.
const std::string& ConfigPath() {
  static const std::string path = [] {
    const std::filesystem::path dir =
        std::filesystem::temp_directory_path() / ("motid_fuzz_config_" + std::to_string(getpid()));
    std::filesystem::create_directories(dir);
    return (dir / "c.yaml").string();
  }();
  return path;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  // The first byte picks the reader and whether a command-line override is added; the rest is
  // the YAML text.
  const std::uint8_t choice = data[0];
  {
    std::ofstream out(ConfigPath(), std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data + 1), static_cast<std::streamsize>(size - 1));
  }
  const bool override = (choice & 8) != 0;
  try {
    switch (choice % 5) {
      case 0: {
        motid::app::Config config = motid::app::Config::Load(ConfigPath());
        if (override) config.Override("solver.threads", "3", "--threads");
        config.Keys(config.root(), "", {"a", "b", "solver", "model", "project_root"});
        break;
      }
      case 1: {
        motid::app::ExciteArgs args;
        args.common.config_path = ConfigPath();
        if (override) args.starts = "2";
        motid::app::ReadExciteRequest(args);
        break;
      }
      case 2: {
        motid::app::OptimizeArgs args;
        args.common.config_path = ConfigPath();
        if (override) args.max_iterations = "5";
        motid::app::ResolveOptimizeRequest(args);
        break;
      }
      case 3: {
        motid::app::CalibrateArgs args;
        args.common.config_path = ConfigPath();
        if (override) args.threads = "2";
        motid::app::ReadCalibrateRequest(args);
        break;
      }
      default:
        motid::app::ReadDynamicsConfig(motid::app::Config::Load(ConfigPath()));
        break;
    }
  } catch (const motid::Error&) {
    return 0;
  }
  return 0;
}
