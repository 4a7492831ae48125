#include "view_arg.h"

#include "args.h"
#include "core/error.h"
#include "format.h"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

namespace vo::cli {

namespace {

Vec3 auto_direction(const std::string& text, const std::string& command) {
    if (text == "auto") return {1, 1, 1};
    Vec3 d = parse_vec3(text.substr(5), command + ": --view auto");
    if (!(max_abs(d) > 0))
        throw UsageError(command + ": --view auto: the direction must not be zero");
    return d;
}

} // namespace

std::string read_text_file(const std::string& path, std::size_t max_bytes) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(path, "", std::string("cannot open: ") + std::strerror(errno));
    std::ostringstream ss;
    ss << in.rdbuf();
    if (in.bad()) throw InputError(path, "", "read error");
    std::string s = ss.str();
    if (s.size() > max_bytes) throw InputError(path, "", "larger than " + format_bytes(max_bytes));
    return s;
}

ViewArg::ViewArg(const std::string& text, const std::string& command) {
    if (text == "auto" || text.compare(0, 5, "auto:") == 0) {
        eye_direction_ = auto_direction(text, command);
        label_ = text == "auto" ? "auto:1,1,1" : text;
    } else if (!text.empty() && text[0] == '{') {
        parsed_ = parse_view(text, "--view");
        label_ = "inline JSON";
    } else {
        parsed_ = parse_view(read_text_file(text, 1 << 20), text);
        label_ = text;
    }
}

View framed_from(const Bounds3& bounds, Vec3 eye_dir, int width, int height, Projection p,
                 double fovy_deg) {
    return framed_view(bounds, -eye_dir, width, height, p, fovy_deg);
}

View ViewArg::resolve(const Bounds3& bounds, std::optional<std::pair<int, int>> size) const {
    if (parsed_) {
        View v = *parsed_;
        if (size) v.width = size->first, v.height = size->second;
        return v;
    }
    auto [w, h] = size.value_or(std::pair<int, int>{512, 512});
    return framed_from(bounds, eye_direction_, w, h, Projection::perspective);
}

} // namespace vo::cli
