#pragma once
// A small JSON reader (views, transfer functions, campaign state) and a streaming writer
// (every --json report). Parse errors are InputErrors naming the source, line and column.
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace vo {

class Json {
  public:
    enum class Type : uint8_t { null, boolean, number, string, array, object };
    using Array = std::vector<Json>;
    using Object = std::vector<std::pair<std::string, Json>>; // keys in file order

    Json() = default;
    static Json boolean(bool b);
    static Json number(double v);
    static Json string(std::string s);
    static Json array(Array a);
    static Json object(Object o);

    // Parses a whole document. Nesting deeper than 64 levels, trailing text, invalid numbers
    // or escapes, and numbers outside double range are errors. Throws InputError.
    static Json parse(std::string_view text, const std::string& source);

    Type type() const { return type_; }
    bool is_null() const { return type_ == Type::null; }
    bool is_bool() const { return type_ == Type::boolean; }
    bool is_number() const { return type_ == Type::number; }
    bool is_string() const { return type_ == Type::string; }
    bool is_array() const { return type_ == Type::array; }
    bool is_object() const { return type_ == Type::object; }

    bool as_bool() const { return bool_; }
    double as_number() const { return number_; }
    const std::string& as_string() const { return string_; }
    const Array& as_array() const { return array_; }
    const Object& as_object() const { return object_; }
    // The member named `key` of an object, or nullptr (also for non-objects).
    const Json* find(std::string_view key) const;

  private:
    Type type_ = Type::null;
    bool bool_ = false;
    double number_ = 0;
    std::string string_;
    Array array_;
    Object object_;
};

const char* to_string(Json::Type t);

// Streaming writer: JsonWriter w; w.begin_object(); w.key("n"); w.value(3); w.end_object();
// Doubles are written in shortest round-trip form; non-finite doubles as null.
class JsonWriter {
  public:
    explicit JsonWriter(bool pretty = true) : pretty_(pretty) {}
    JsonWriter& begin_object();
    JsonWriter& end_object();
    JsonWriter& begin_array();
    JsonWriter& end_array();
    JsonWriter& key(std::string_view k);
    JsonWriter& value(double v);
    JsonWriter& value(std::int64_t v);
    JsonWriter& value(std::uint64_t v);
    JsonWriter& value(int v) { return value(static_cast<std::int64_t>(v)); }
    JsonWriter& value(unsigned v) { return value(static_cast<std::uint64_t>(v)); }
    JsonWriter& value(long long v) { return value(static_cast<std::int64_t>(v)); }
    JsonWriter& value(unsigned long long v) { return value(static_cast<std::uint64_t>(v)); }
    JsonWriter& value(bool v);
    JsonWriter& value(std::string_view s);
    JsonWriter& value(const char* s) { return value(std::string_view(s)); }
    JsonWriter& value(const std::string& s) { return value(std::string_view(s)); }
    JsonWriter& null();
    // Writes an already-built value.
    JsonWriter& value(const Json& j);
    template <typename T>
    JsonWriter& field(std::string_view k, const T& v) {
        key(k);
        return value(v);
    }
    const std::string& str() const { return out_; }

  private:
    void before_value();
    void newline();
    bool pretty_;
    std::string out_;
    std::vector<bool> first_; // per open container: no element written yet
    bool after_key_ = false;
};

// Escapes a string as a JSON string literal (with quotes).
std::string json_quote(std::string_view s);

} // namespace vo
