#include "wmrnav/core/JsonWriter.h"

#include <cmath>
#include <cstdio>

#include "wmrnav/core/Error.h"

namespace wmrnav {

std::string JsonWriter::escape(const std::string& s) {
  std::string r;
  r.reserve(s.size() + 2);
  for (const char ch : s) {
    const auto c = static_cast<unsigned char>(ch);
    switch (c) {
      case '"':
        r += "\\\"";
        break;
      case '\\':
        r += "\\\\";
        break;
      case '\n':
        r += "\\n";
        break;
      case '\r':
        r += "\\r";
        break;
      case '\t':
        r += "\\t";
        break;
      default:
        if (c < 0x20) {
          char buf[8];
          std::snprintf(buf, sizeof buf, "\\u%04x", c);
          r += buf;
        } else {
          r += ch;
        }
    }
  }
  return r;
}

void JsonWriter::newline() {
  if (indent_ <= 0 || inlineDepth_ > 0) return;
  out_ << '\n' << std::string(stack_.size() * static_cast<std::size_t>(indent_), ' ');
}

void JsonWriter::separate() {
  if (afterKey_) {
    afterKey_ = false;
    return;
  }
  if (stack_.empty()) return;
  Level& l = stack_.back();
  if (!l.array) throw InvalidArgument("JsonWriter: value inside an object needs a key");
  if (!l.empty) out_ << (inlineDepth_ > 0 ? ", " : ",");
  l.empty = false;
  newline();
}

JsonWriter& JsonWriter::key(const std::string& k) {
  if (stack_.empty() || stack_.back().array)
    throw InvalidArgument("JsonWriter: key outside an object");
  Level& l = stack_.back();
  if (!l.empty) out_ << ',';
  l.empty = false;
  newline();
  out_ << '"' << escape(k) << (indent_ > 0 ? "\": " : "\":");
  afterKey_ = true;
  return *this;
}

JsonWriter& JsonWriter::beginObject() {
  separate();
  out_ << '{';
  stack_.push_back({false, true});
  return *this;
}

JsonWriter& JsonWriter::endObject() {
  if (stack_.empty() || stack_.back().array)
    throw InvalidArgument("JsonWriter: unbalanced endObject");
  const bool empty = stack_.back().empty;
  stack_.pop_back();
  if (!empty) newline();
  out_ << '}';
  return *this;
}

JsonWriter& JsonWriter::beginArray() {
  separate();
  out_ << '[';
  stack_.push_back({true, true});
  return *this;
}

JsonWriter& JsonWriter::endArray() {
  if (stack_.empty() || !stack_.back().array)
    throw InvalidArgument("JsonWriter: unbalanced endArray");
  const bool empty = stack_.back().empty;
  stack_.pop_back();
  if (!empty) newline();
  out_ << ']';
  return *this;
}

JsonWriter& JsonWriter::value(double v) {
  separate();
  if (!std::isfinite(v)) {
    out_ << "null";
  } else {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.10g", v);
    out_ << buf;
  }
  return *this;
}

JsonWriter& JsonWriter::value(std::int64_t v) {
  separate();
  out_ << v;
  return *this;
}

JsonWriter& JsonWriter::value(std::uint64_t v) {
  separate();
  out_ << v;
  return *this;
}

JsonWriter& JsonWriter::value(bool v) {
  separate();
  out_ << (v ? "true" : "false");
  return *this;
}

JsonWriter& JsonWriter::value(const std::string& v) {
  separate();
  out_ << '"' << escape(v) << '"';
  return *this;
}

JsonWriter& JsonWriter::raw(const std::string& json) {
  separate();
  out_ << json;
  return *this;
}

JsonWriter& JsonWriter::null() {
  separate();
  out_ << "null";
  return *this;
}

JsonWriter& JsonWriter::numbers(const std::vector<double>& v) {
  beginArray();
  ++inlineDepth_;
  for (double d : v) value(d);
  --inlineDepth_;
  stack_.pop_back();
  out_ << ']';
  return *this;
}

}  // namespace wmrnav
