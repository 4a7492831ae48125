// libFuzzer target: the AVS UCD reader (vo::read_ucd) on arbitrary bytes. Valid outcomes: an
// InputError, or a mesh that validates and round-trips through vtk_bytes (fuzz_common.h).
// Seeds: fuzz/corpus/fuzz_ucd, dictionary fuzz/corpus/fuzz_ucd.dict.
#include "fuzz_common.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const std::string_view bytes(reinterpret_cast<const char*>(data), size);
    const vo::ReadOptions options = vo::fuzz::fuzz_read_options();
    auto mesh = vo::fuzz::read_or_reject([&] { return vo::read_ucd(bytes, "fuzz.inp", options); });
    if (mesh) vo::fuzz::check_mesh(*mesh);
    return 0;
}
