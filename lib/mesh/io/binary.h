#pragma once
// Big-endian binary values of VTK legacy files (internal to lib/mesh/io): the data type names a
// file may use, their sizes, and exact decoding and encoding.
#include <bit>
#include <cstdint>
#include <cstring>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>

namespace vo::io {

enum class VtkType : uint8_t { bit, u8, i8, u16, i16, u32, i32, u64, i64, f32, f64, string };

// The type of a VTK legacy type name (case-insensitive): "float", "vtktypeint64", ... "long" is
// taken as 8 bytes (as written on LP64 systems), "vtkIdType" as 4 bytes (VTK writes it as int).
std::optional<VtkType> vtk_type_from_name(std::string_view name);
// Bytes per value; 0 for bit and string (not fixed).
std::size_t vtk_type_size(VtkType t);
bool vtk_type_is_integer(VtkType t); // bit counts as an integer type

template <class T>
T load_be(const char* p) {
    if constexpr (sizeof(T) == 1) {
        T v;
        std::memcpy(&v, p, 1);
        return v;
    } else {
        using U = std::conditional_t<sizeof(T) == 2, uint16_t,
                                     std::conditional_t<sizeof(T) == 4, uint32_t, uint64_t>>;
        U u;
        std::memcpy(&u, p, sizeof u);
        if constexpr (std::endian::native == std::endian::little) {
            if constexpr (sizeof(T) == 2) u = __builtin_bswap16(u);
            if constexpr (sizeof(T) == 4) u = __builtin_bswap32(u);
            if constexpr (sizeof(T) == 8) u = __builtin_bswap64(u);
        }
        return std::bit_cast<T>(u);
    }
}

template <class T>
void append_be(std::string& out, T v) {
    using U = std::conditional_t<sizeof(T) == 4, uint32_t, uint64_t>;
    static_assert(sizeof(T) == 4 || sizeof(T) == 8);
    U u = std::bit_cast<U>(v);
    if constexpr (std::endian::native == std::endian::little) {
        if constexpr (sizeof(T) == 4) u = __builtin_bswap32(u);
        if constexpr (sizeof(T) == 8) u = __builtin_bswap64(u);
    }
    char b[sizeof u];
    std::memcpy(b, &u, sizeof u);
    out.append(b, sizeof u);
}

// Calls f(T{}) with the C++ type of a fixed-size numeric VtkType (not bit or string).
template <class F>
void with_cpp_type(VtkType t, F&& f) {
    switch (t) {
    case VtkType::u8:
        f(uint8_t{});
        break;
    case VtkType::i8:
        f(int8_t{});
        break;
    case VtkType::u16:
        f(uint16_t{});
        break;
    case VtkType::i16:
        f(int16_t{});
        break;
    case VtkType::u32:
        f(uint32_t{});
        break;
    case VtkType::i32:
        f(int32_t{});
        break;
    case VtkType::u64:
        f(uint64_t{});
        break;
    case VtkType::i64:
        f(int64_t{});
        break;
    case VtkType::f32:
        f(float{});
        break;
    case VtkType::f64:
        f(double{});
        break;
    case VtkType::bit:
    case VtkType::string:
        break;
    }
}

// %XX decoding of VTK 5 array names (VTK encodes blanks, '%', '"' and non-printable bytes).
std::string decode_vtk_name(std::string_view encoded);
std::string encode_vtk_name(std::string_view name);

} // namespace vo::io
