// Fuzzes ReadCsv: every input must parse or throw motid::Error. What parses must write and read
// back with the same shape.
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

#include "motid/core/error.h"
#include "motid/io/csv.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  motid::TimeTable table;
  try {
    table = motid::ReadCsv(in, "fuzz.csv");
  } catch (const motid::Error&) {
    return 0;
  }
  std::ostringstream out;
  try {
    motid::WriteCsv(out, table, {.write_comments = true});
  } catch (const motid::Error&) {
    return 0;
  }
  std::istringstream again(out.str());
  const motid::TimeTable back = motid::ReadCsv(again, "rewritten.csv");
  if (back.num_rows() != table.num_rows() || back.labels != table.labels ||
      back.in_degrees != table.in_degrees)
    __builtin_trap();
  return 0;
}
