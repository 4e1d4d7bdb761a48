// Fuzzes ReadOpenSimTable (.mot/.sto): every input must parse or throw motid::Error. What parses
// must write and read back with the same shape.
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

#include "motid/core/error.h"
#include "motid/io/opensim_table.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  motid::TimeTable table;
  try {
    table = motid::ReadOpenSimTable(in, "fuzz.mot");
  } catch (const motid::Error&) {
    return 0;
  }
  std::ostringstream out;
  try {
    motid::WriteOpenSimTable(out, table, "fuzz");
  } catch (const motid::Error&) {
    return 0;  // e.g. a label holding a line break
  }
  std::istringstream again(out.str());
  const motid::TimeTable back = motid::ReadOpenSimTable(again, "rewritten.mot");
  if (back.num_rows() != table.num_rows() || back.labels != table.labels ||
      back.in_degrees != table.in_degrees)
    __builtin_trap();
  return 0;
}
