#pragma once
// Reading JSON with errors that point at the problem (line and column for syntax, a JSON pointer
// for content), and writing it deterministically: keys in a fixed order, numbers in the shortest
// form that reads back to the same double, independent of the locale.
#include <filesystem>
#include <initializer_list>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/geometry.h"

namespace gs {

using Json = nlohmann::ordered_json;

// Parses text; `name` is what errors call the document. Rejects syntax errors (with line and
// column), trailing garbage and duplicate keys.
Json parse_json(const std::string& text, const std::string& name);
Json read_json_file(const std::filesystem::path& path);  // name = the path as given
std::string dump_json(const Json& j);                     // 2-space indent, trailing newline

// A position inside a parsed document. Every accessor throws gs::Error("<doc>: <pointer>: ...").
class JsonView {
 public:
  JsonView(const Json& j, std::string document, std::string pointer = "")
      : j_(&j), doc_(std::move(document)), ptr_(std::move(pointer)) {}

  const Json& raw() const { return *j_; }
  const std::string& document() const { return doc_; }
  std::string where() const { return doc_ + ": " + (ptr_.empty() ? "/" : ptr_); }
  [[noreturn]] void fail(const std::string& what) const;

  bool has(const std::string& key) const;
  JsonView operator[](const std::string& key) const;  // required member
  JsonView operator[](size_t index) const;
  std::optional<JsonView> optional(const std::string& key) const;
  // Rejects members not in `allowed` (the schemas say additionalProperties: false).
  void only_keys(std::initializer_list<const char*> allowed) const;

  void expect_object() const;
  size_t array_size() const;  // also checks it is an array
  double number() const;      // finite
  double positive() const;    // finite and > 0
  double non_negative() const;
  long long integer() const;
  long long integer_in(long long lo, long long hi) const;
  bool boolean() const;
  std::string string() const;
  Point2 point2() const;  // [x, y]
  Point3 point3() const;  // [x, y, z]

 private:
  const Json* j_;
  std::string doc_;
  std::string ptr_;
};

Json to_json(const Point2& p);
Json to_json(const Point3& p);

}  // namespace gs
