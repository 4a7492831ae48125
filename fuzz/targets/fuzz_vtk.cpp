// libFuzzer target: the VTK legacy reader (vo::read_vtk) on arbitrary bytes, ASCII and BINARY,
// classic and 5.1 layouts alike. Valid outcomes: an InputError, or a mesh that validates and
// round-trips through vtk_bytes (fuzz_common.h). Seeds: fuzz/corpus/fuzz_vtk, dictionary
// fuzz/corpus/fuzz_vtk.dict.
#include "fuzz_common.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const std::string_view bytes(reinterpret_cast<const char*>(data), size);
    const vo::ReadOptions options = vo::fuzz::fuzz_read_options();
    auto mesh = vo::fuzz::read_or_reject([&] { return vo::read_vtk(bytes, "fuzz.vtk", options); });
    if (mesh) vo::fuzz::check_mesh(*mesh);
    return 0;
}
