// libFuzzer target: the TetGen reader (vo::read_tetgen) on a .node/.ele pair cut from one input:
// the bytes before the first NUL byte are the .node file and the bytes after it the .ele file;
// an input without a NUL byte is cut in half (the .node file gets the shorter half). Valid
// outcomes: an InputError, or a mesh that validates and round-trips through vtk_bytes
// (fuzz_common.h). Seeds: fuzz/corpus/fuzz_tetgen (NODE \0 ELE), dictionary
// fuzz/corpus/fuzz_tetgen.dict.
#include "fuzz_common.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const std::string_view bytes(reinterpret_cast<const char*>(data), size);
    std::string_view node, ele;
    if (const std::size_t nul = bytes.find('\0'); nul != std::string_view::npos) {
        node = bytes.substr(0, nul), ele = bytes.substr(nul + 1);
    } else {
        node = bytes.substr(0, size / 2), ele = bytes.substr(size / 2);
    }
    const vo::ReadOptions options = vo::fuzz::fuzz_read_options();
    auto mesh =
        vo::fuzz::read_or_reject([&] { return vo::read_tetgen(node, ele, "fuzz", options); });
    if (mesh) vo::fuzz::check_mesh(*mesh);
    return 0;
}
