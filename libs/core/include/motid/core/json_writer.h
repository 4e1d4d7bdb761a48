// A small streaming JSON writer for the results of motid subcommands.
#pragma once

#include <ostream>
#include <string_view>
#include <vector>

#include <Eigen/Core>

namespace motid {

/// Writes indented JSON to a stream: one member or element per line, except that number arrays
/// (NumberArray, Matrix) stay on one line. Numbers use the shortest text that reads back exactly;
/// non-finite numbers become null. Calls must nest correctly (Key only inside objects, one value
/// after each Key); the writer asserts this in debug builds.
class JsonWriter {
 public:
  explicit JsonWriter(std::ostream* out) : out_(out) {}

  void BeginObject();
  void EndObject();
  void BeginArray();
  void EndArray();
  /// The name of the next member of the current object.
  void Key(std::string_view key);

  void String(std::string_view value);
  void Number(double value);
  void Integer(long long value);
  void Bool(bool value);
  void Null();
  /// [x0, x1, ...] on one line.
  void NumberArray(const Eigen::Ref<const Eigen::VectorXd>& values);
  /// [[row 0], [row 1], ...] on one line.
  void Matrix(const Eigen::Ref<const Eigen::MatrixXd>& values);

  /// Convenience: Key(key) followed by the value.
  void Member(std::string_view key, std::string_view value) {
    Key(key);
    String(value);
  }
  void Member(std::string_view key, const char* value) { Member(key, std::string_view(value)); }
  void Member(std::string_view key, double value) {
    Key(key);
    Number(value);
  }
  void Member(std::string_view key, int value) {
    Key(key);
    Integer(value);
  }
  void Member(std::string_view key, const Eigen::Ref<const Eigen::VectorXd>& values) {
    Key(key);
    NumberArray(values);
  }

 private:
  struct Level {
    bool is_object;
    int count;
  };
  void BeforeValue();
  void Close(char bracket, bool is_object);
  void NewLine(std::size_t depth);
  void WriteNumber(double value);
  void WriteQuoted(std::string_view value);

  std::ostream* out_;
  std::vector<Level> stack_;
  bool after_key_ = false;
};

}  // namespace motid
