// A small streaming JSON writer for reports (CLI outputs, benchmark sidecars). Emitting JSON is
// all wmrnav needs, so no JSON library dependency: this escapes strings, writes non-finite
// numbers as null (JSON has no NaN/inf) and keeps separators right.
#pragma once

#include <cstdint>
#include <ostream>
#include <string>
#include <vector>

namespace wmrnav {

class JsonWriter {
 public:
  /// @param indent spaces per level; 0 writes compact JSON.
  explicit JsonWriter(std::ostream& out, int indent = 2) : out_(out), indent_(indent) {}

  JsonWriter& beginObject();
  JsonWriter& endObject();
  JsonWriter& beginArray();
  JsonWriter& endArray();
  /// Object key; the next call writes its value.
  JsonWriter& key(const std::string& k);

  JsonWriter& value(double v);
  JsonWriter& value(int v) { return value(static_cast<std::int64_t>(v)); }
  JsonWriter& value(unsigned v) { return value(static_cast<std::uint64_t>(v)); }
  JsonWriter& value(std::int64_t v);
  JsonWriter& value(std::uint64_t v);
  JsonWriter& value(bool v);
  JsonWriter& value(const std::string& v);
  JsonWriter& value(const char* v) { return value(std::string(v)); }
  JsonWriter& null();
  /// A value that is already JSON text (e.g. written by another JsonWriter), inserted as is.
  JsonWriter& raw(const std::string& json);
  /// [a, b, c] on one line (poses, points).
  JsonWriter& numbers(const std::vector<double>& v);

  template <class T>
  JsonWriter& field(const std::string& k, const T& v) {
    key(k);
    return value(v);
  }

  static std::string escape(const std::string& s);

 private:
  void separate();
  void newline();
  std::ostream& out_;
  int indent_;
  struct Level {
    bool array;
    bool empty;
  };
  std::vector<Level> stack_;
  bool afterKey_ = false;
  int inlineDepth_ = 0;
};

}  // namespace wmrnav
