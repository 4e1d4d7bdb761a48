#include "motid/core/json_writer.h"

#include <cassert>
#include <cmath>
#include <cstdio>

#include "motid/core/format.h"

namespace motid {

void JsonWriter::NewLine(std::size_t depth) {
  *out_ << '\n';
  for (std::size_t i = 0; i < depth; ++i) *out_ << "  ";
}

void JsonWriter::BeforeValue() {
  if (after_key_) {
    after_key_ = false;
    return;
  }
  if (stack_.empty()) return;
  assert(!stack_.back().is_object && "a value inside an object needs a Key first");
  if (stack_.back().count++ > 0) *out_ << ',';
  NewLine(stack_.size());
}

void JsonWriter::Close(char bracket, bool is_object) {
  assert(!stack_.empty() && stack_.back().is_object == is_object && !after_key_);
  (void)is_object;
  const bool had_members = stack_.back().count > 0;
  stack_.pop_back();
  if (had_members) NewLine(stack_.size());
  *out_ << bracket;
  if (stack_.empty()) *out_ << '\n';
}

void JsonWriter::BeginObject() {
  BeforeValue();
  *out_ << '{';
  stack_.push_back({true, 0});
}

void JsonWriter::EndObject() { Close('}', true); }

void JsonWriter::BeginArray() {
  BeforeValue();
  *out_ << '[';
  stack_.push_back({false, 0});
}

void JsonWriter::EndArray() { Close(']', false); }

void JsonWriter::Key(std::string_view key) {
  assert(!stack_.empty() && stack_.back().is_object && !after_key_);
  if (stack_.back().count++ > 0) *out_ << ',';
  NewLine(stack_.size());
  WriteQuoted(key);
  *out_ << ": ";
  after_key_ = true;
}

void JsonWriter::String(std::string_view value) {
  BeforeValue();
  WriteQuoted(value);
}

void JsonWriter::WriteQuoted(std::string_view value) {
  *out_ << '"';
  for (const char c : value) {
    switch (c) {
      case '"':
        *out_ << "\\\"";
        break;
      case '\\':
        *out_ << "\\\\";
        break;
      case '\n':
        *out_ << "\\n";
        break;
      case '\t':
        *out_ << "\\t";
        break;
      case '\r':
        *out_ << "\\r";
        break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          char escaped[8];
          std::snprintf(escaped, sizeof(escaped), "\\u%04x", static_cast<unsigned>(c));
          *out_ << escaped;
        } else {
          *out_ << c;
        }
    }
  }
  *out_ << '"';
}

void JsonWriter::WriteNumber(double value) {
  if (std::isfinite(value)) {
    *out_ << FormatShortest(value);
  } else {
    *out_ << "null";
  }
}

void JsonWriter::Number(double value) {
  BeforeValue();
  WriteNumber(value);
}

void JsonWriter::Integer(long long value) {
  BeforeValue();
  *out_ << value;
}

void JsonWriter::Bool(bool value) {
  BeforeValue();
  *out_ << (value ? "true" : "false");
}

void JsonWriter::Null() {
  BeforeValue();
  *out_ << "null";
}

void JsonWriter::NumberArray(const Eigen::Ref<const Eigen::VectorXd>& values) {
  BeforeValue();
  *out_ << '[';
  for (Eigen::Index i = 0; i < values.size(); ++i) {
    if (i > 0) *out_ << ", ";
    WriteNumber(values[i]);
  }
  *out_ << ']';
}

void JsonWriter::Matrix(const Eigen::Ref<const Eigen::MatrixXd>& values) {
  BeforeValue();
  *out_ << '[';
  for (Eigen::Index r = 0; r < values.rows(); ++r) {
    if (r > 0) *out_ << ", ";
    *out_ << '[';
    for (Eigen::Index c = 0; c < values.cols(); ++c) {
      if (c > 0) *out_ << ", ";
      WriteNumber(values(r, c));
    }
    *out_ << ']';
  }
  *out_ << ']';
}

}  // namespace motid
