#pragma once
// Small helpers the commands share: reading a mesh with its notices on standard error, the
// options every mesh command takes, and emitting a JSON document.
#include "args.h"
#include "cli.h"
#include "core/json.h"
#include "mesh/mesh.h"

#include <optional>
#include <string>
#include <utility>

namespace vo::cli {

// read_mesh with ReadOptions::scalar = `scalar`; prints the reader's notices to io.err as
// "visorder: FILE: notice". `seconds` receives the reading time.
Mesh load_mesh(const std::string& path, const std::string& scalar, Io& io, double& seconds);

// --size WxH if given.
std::optional<std::pair<int, int>> size_option(const Args& args);
// --threads N: 0 means every hardware thread; default 1.
unsigned threads_option(const Args& args);

// --sorter S (default sxmpvo), checked against sorter_names() before any file is read.
std::string checked_sorter_name(const Args& args);

// Writes the document and a newline to io.out.
void emit_json(Io& io, const JsonWriter& w);

void write_vec3_json(JsonWriter& w, const Vec3& v);

} // namespace vo::cli
