#include "mesh/io/binary.h"

#include "mesh/io/scanner.h"

namespace vo::io {

std::optional<VtkType> vtk_type_from_name(std::string_view name) {
    struct Entry {
        const char* name;
        VtkType type;
    };
    static constexpr Entry table[] = {
        {"bit", VtkType::bit},
        {"unsigned_char", VtkType::u8},
        {"char", VtkType::i8},
        {"signed_char", VtkType::i8},
        {"unsigned_short", VtkType::u16},
        {"short", VtkType::i16},
        {"unsigned_int", VtkType::u32},
        {"int", VtkType::i32},
        {"unsigned_long", VtkType::u64},
        {"long", VtkType::i64},
        {"vtkidtype", VtkType::i32},
        {"vtktypeint8", VtkType::i8},
        {"vtktypeuint8", VtkType::u8},
        {"vtktypeint16", VtkType::i16},
        {"vtktypeuint16", VtkType::u16},
        {"vtktypeint32", VtkType::i32},
        {"vtktypeuint32", VtkType::u32},
        {"vtktypeint64", VtkType::i64},
        {"vtktypeuint64", VtkType::u64},
        {"float", VtkType::f32},
        {"double", VtkType::f64},
        {"vtktypefloat32", VtkType::f32},
        {"vtktypefloat64", VtkType::f64},
        {"string", VtkType::string},
        {"utf8_string", VtkType::string},
        {"variant", VtkType::string},
    };
    for (const Entry& e : table)
        if (iequals(name, e.name)) return e.type;
    return std::nullopt;
}

std::size_t vtk_type_size(VtkType t) {
    switch (t) {
    case VtkType::u8:
    case VtkType::i8:
        return 1;
    case VtkType::u16:
    case VtkType::i16:
        return 2;
    case VtkType::u32:
    case VtkType::i32:
    case VtkType::f32:
        return 4;
    case VtkType::u64:
    case VtkType::i64:
    case VtkType::f64:
        return 8;
    case VtkType::bit:
    case VtkType::string:
        return 0;
    }
    return 0;
}

bool vtk_type_is_integer(VtkType t) {
    return t != VtkType::f32 && t != VtkType::f64 && t != VtkType::string;
}

namespace {
int hex_digit(char c) {
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    if (c >= 'A' && c <= 'F') return c - 'A' + 10;
    return -1;
}
} // namespace

std::string decode_vtk_name(std::string_view s) {
    std::string r;
    r.reserve(s.size());
    for (std::size_t i = 0; i < s.size(); ++i) {
        int hi = 0, lo = 0;
        if (s[i] == '%' && i + 2 < s.size() && (hi = hex_digit(s[i + 1])) >= 0 &&
            (lo = hex_digit(s[i + 2])) >= 0) {
            r += static_cast<char>(hi * 16 + lo);
            i += 2;
        } else {
            r += s[i];
        }
    }
    return r;
}

std::string encode_vtk_name(std::string_view s) {
    static const char* hex = "0123456789ABCDEF";
    std::string r;
    for (char c : s) {
        auto u = static_cast<unsigned char>(c);
        if (u <= ' ' || u > '~' || c == '%' || c == '"') {
            r += '%';
            r += hex[u >> 4];
            r += hex[u & 15];
        } else {
            r += c;
        }
    }
    return r;
}

} // namespace vo::io
