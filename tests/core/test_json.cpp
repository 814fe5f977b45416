#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "wmrnav/core/Error.h"
#include "wmrnav/core/JsonWriter.h"

using wmrnav::JsonWriter;

TEST(JsonWriter, CompactDocument) {
  std::ostringstream s;
  JsonWriter w(s, 0);
  w.beginObject().field("name", "a\"b\n").field("n", 3).field("x", 0.5).field("ok", true);
  w.key("nan").value(std::nan(""));
  w.key("path").beginArray().numbers({1, 2, 3.25}).numbers({}).endArray();
  w.key("empty").beginObject().endObject();
  w.endObject();
  EXPECT_EQ(s.str(),
            "{\"name\":\"a\\\"b\\n\",\"n\":3,\"x\":0.5,\"ok\":true,\"nan\":null,"
            "\"path\":[[1, 2, 3.25],[]],\"empty\":{}}");
}

TEST(JsonWriter, IndentedDocument) {
  std::ostringstream s;
  JsonWriter w(s, 2);
  w.beginObject().field("a", 1).key("b").beginArray().value(2).endArray().endObject();
  EXPECT_EQ(s.str(), "{\n  \"a\": 1,\n  \"b\": [\n    2\n  ]\n}");
}

TEST(JsonWriter, MisuseThrows) {
  std::ostringstream s;
  JsonWriter w(s);
  w.beginObject();
  EXPECT_THROW(w.value(1), wmrnav::InvalidArgument);
  EXPECT_THROW(w.endArray(), wmrnav::InvalidArgument);
  EXPECT_EQ(JsonWriter::escape(std::string("\x01", 1)), "\\u0001");
}

TEST(JsonWriter, RawValuesAndUnsigned) {
  std::ostringstream inner;
  wmrnav::JsonWriter iw(inner, 0);
  iw.beginArray().value(1u).value("a\x01").endArray();
  std::ostringstream out;
  wmrnav::JsonWriter w(out, 0);
  w.beginObject().field("n", 7u).key("inner").raw(inner.str()).field("z", false).endObject();
  EXPECT_EQ(out.str(), "{\"n\":7,\"inner\":[1,\"a\\u0001\"],\"z\":false}");
}
