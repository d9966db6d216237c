#include "core/json_io.h"

#include <cctype>
#include <climits>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

#include "core/error.h"
#include "core/input.h"

namespace gs {
namespace {

std::string line_and_column(const std::string& text, size_t byte) {
  size_t line = 1, column = 1;
  for (size_t i = 0; i < byte && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  return "line " + std::to_string(line) + ", column " + std::to_string(column);
}

std::string escape_pointer_token(const std::string& key) {
  std::string out;
  for (char c : key) {
    if (c == '~') out += "~0";
    else if (c == '/') out += "~1";
    else out += c;
  }
  return out;
}

// nlohmann's messages start with "[json.exception.parse_error.101] parse error at line 1, column 5: ";
// keep only what follows the last ": " of that preamble.
std::string short_parse_message(const std::string& what) {
  auto pos = what.find("syntax error while parsing");
  std::string msg = pos != std::string::npos ? what.substr(pos)
                    : what.rfind(": ") != std::string::npos ? what.substr(what.rfind(": ") + 2)
                                                            : what;
  // The message quotes what was read last, which may hold newlines or binary bytes: errors are
  // one line of text.
  std::string out;
  for (char c : msg) {
    if (c == '\n') out += "\\n";
    else if (c == '\r') out += "\\r";
    else if (c == '\t') out += "\\t";
    else if (static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) >= 0x7f) out += '?';  // binary
    else out += c;
  }
  return out;
}

// Where the number token `number` stands in `text` as a whole token (not inside a longer number
// or a string of digits), npos if nowhere.
size_t find_number(const std::string& text, const std::string& number) {
  auto part_of_number = [](char c) {
    return std::isdigit(static_cast<unsigned char>(c)) || c == '.' || c == '-' || c == '+' || c == 'e' || c == 'E';
  };
  if (number.empty()) return std::string::npos;
  for (size_t at = text.find(number); at != std::string::npos; at = text.find(number, at + 1)) {
    size_t end = at + number.size();
    if ((at == 0 || !part_of_number(text[at - 1])) && (end == text.size() || !part_of_number(text[end])))
      return at;
  }
  return std::string::npos;
}

}  // namespace

Json parse_json(const std::string& text, const std::string& name) {
  // Duplicate keys are detected while parsing: nlohmann would silently keep the last one.
  std::vector<std::set<std::string>> keys_per_object;
  std::string duplicate;
  auto callback = [&](int /*depth*/, Json::parse_event_t event, Json& parsed) {
    switch (event) {
      case Json::parse_event_t::object_start: keys_per_object.emplace_back(); break;
      case Json::parse_event_t::object_end: keys_per_object.pop_back(); break;
      case Json::parse_event_t::key:
        if (!keys_per_object.empty() && !keys_per_object.back().insert(parsed.get<std::string>()).second &&
            duplicate.empty())
          duplicate = parsed.get<std::string>();
        break;
      default: break;
    }
    return true;
  };
  Json j;
  try {
    j = Json::parse(text, callback, /*allow_exceptions=*/true, /*ignore_comments=*/false);
  } catch (const Json::parse_error& e) {
    throw Error(name, line_and_column(text, e.byte == 0 ? 0 : e.byte - 1) + ": " +
                          short_parse_message(e.what()));
  } catch (const Json::out_of_range& e) {
    // "number overflow parsing '1e999'": no position comes with it, so find the literal.
    const std::string what = e.what();
    const size_t open = what.find('\''), close = what.rfind('\'');
    if (open != std::string::npos && close > open) {
      const std::string literal = what.substr(open + 1, close - open - 1);
      const size_t at = find_number(text, literal);
      throw Error(name, (at != std::string::npos ? line_and_column(text, at) + ": " : std::string()) + "number " +
                            literal + " is out of range");
    }
    throw Error(name, short_parse_message(what));
  } catch (const Json::exception& e) {
    throw Error(name, short_parse_message(e.what()));
  }
  if (!duplicate.empty()) throw Error(name, "duplicate key \"" + duplicate + "\"");
  return j;
}

Json read_json_file(const std::filesystem::path& path) {
  std::ifstream in = open_input_file(path);
  std::ostringstream buffer;
  buffer << in.rdbuf();
  return parse_json(buffer.str(), path.string());
}

std::string dump_json(const Json& j) { return j.dump(2) + "\n"; }

void JsonView::fail(const std::string& what) const { throw Error(where(), what); }

bool JsonView::has(const std::string& key) const { return j_->is_object() && j_->contains(key); }

JsonView JsonView::operator[](const std::string& key) const {
  expect_object();
  auto it = j_->find(key);
  if (it == j_->end()) fail("missing required member \"" + key + "\"");
  return JsonView(*it, doc_, ptr_ + "/" + escape_pointer_token(key));
}

JsonView JsonView::operator[](size_t index) const {
  if (!j_->is_array() || index >= j_->size()) fail("no element " + std::to_string(index));
  return JsonView((*j_)[index], doc_, ptr_ + "/" + std::to_string(index));
}

std::optional<JsonView> JsonView::optional(const std::string& key) const {
  expect_object();
  auto it = j_->find(key);
  if (it == j_->end() || it->is_null()) return std::nullopt;
  return JsonView(*it, doc_, ptr_ + "/" + escape_pointer_token(key));
}

void JsonView::only_keys(std::initializer_list<const char*> allowed) const {
  expect_object();
  for (auto it = j_->begin(); it != j_->end(); ++it) {
    bool known = false;
    for (const char* a : allowed) known = known || it.key() == a;
    if (!known)
      JsonView(it.value(), doc_, ptr_ + "/" + escape_pointer_token(it.key())).fail("unknown member");
  }
}

void JsonView::expect_object() const {
  if (!j_->is_object()) fail("must be an object");
}

size_t JsonView::array_size() const {
  if (!j_->is_array()) fail("must be an array");
  return j_->size();
}

double JsonView::number() const {
  if (!j_->is_number()) fail("must be a number");
  double v = j_->get<double>();
  if (!std::isfinite(v)) fail("must be finite");
  return v;
}

double JsonView::positive() const {
  double v = number();
  if (!(v > 0)) fail("must be > 0");
  return v;
}

double JsonView::non_negative() const {
  double v = number();
  if (v < 0) fail("must be >= 0");
  return v;
}

long long JsonView::integer() const {
  // Above LLONG_MAX nlohmann keeps an unsigned value, which get<long long>() would wrap around
  // (18446744073709551615 would read as -1).
  if (j_->is_number_unsigned() && j_->get<unsigned long long>() > static_cast<unsigned long long>(LLONG_MAX))
    fail("must be an integer of at most " + std::to_string(LLONG_MAX));
  if (j_->is_number_integer()) return j_->get<long long>();
  if (j_->is_number_float()) {
    double v = j_->get<double>();
    if (std::isfinite(v) && v == std::floor(v) && std::fabs(v) < 9e15) return static_cast<long long>(v);
  }
  fail("must be an integer");
}

long long JsonView::integer_in(long long lo, long long hi) const {
  long long v = integer();
  if (v < lo || v > hi) fail("must be between " + std::to_string(lo) + " and " + std::to_string(hi));
  return v;
}

bool JsonView::boolean() const {
  if (!j_->is_boolean()) fail("must be true or false");
  return j_->get<bool>();
}

std::string JsonView::string() const {
  if (!j_->is_string()) fail("must be a string");
  return j_->get<std::string>();
}

Point2 JsonView::point2() const {
  if (array_size() != 2) fail("must be [x, y]");
  return {(*this)[0].number(), (*this)[1].number()};
}

Point3 JsonView::point3() const {
  if (array_size() != 3) fail("must be [x, y, z]");
  return {(*this)[0].number(), (*this)[1].number(), (*this)[2].number()};
}

Json to_json(const Point2& p) { return Json::array({p.x(), p.y()}); }
Json to_json(const Point3& p) { return Json::array({p.x, p.y, p.z}); }

}  // namespace gs
