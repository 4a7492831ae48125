#pragma once
// The `--view V` argument shared by the commands: a path to a JSON view file, inline JSON (text
// starting with '{'), or `auto[:X,Y,Z]`, a framed perspective view of the mesh bounds with the
// eye in direction X,Y,Z from the centre (default 1,1,1). `--size WxH` sets the image size
// (auto views: default 512x512; JSON views: overrides their width and height).
#include "core/vec.h"
#include "view/view.h"

#include <optional>
#include <string>
#include <utility>

namespace vo::cli {

class ViewArg {
  public:
    // Parses the text now: a file is read and parsed (InputError naming the file and the key,
    // exit 3); inline JSON likewise ("--view"); a bad auto direction is a UsageError (exit 2).
    ViewArg(const std::string& text, const std::string& command);

    bool is_auto() const { return !parsed_.has_value(); }
    // The view for a mesh with these bounds; `size` overrides the image size when given.
    // Approximate (framing uses double arithmetic); the returned view is then used exactly.
    View resolve(const Bounds3& bounds, std::optional<std::pair<int, int>> size) const;
    // How the view was given, for reports: "auto:1,1,1", "view.json", "inline JSON".
    const std::string& label() const { return label_; }

  private:
    std::optional<View> parsed_;
    Vec3 eye_direction_{1, 1, 1};
    std::string label_;
};

// The framed view of `bounds` with the eye in direction `eye_dir` from the centre (so the camera
// looks along -eye_dir): framed_view(bounds, -eye_dir, ...). Approximate.
View framed_from(const Bounds3& bounds, Vec3 eye_dir, int width, int height, Projection p,
                 double fovy_deg = 30.0);

// Reads a whole text file (views, orders); InputError(path, "", why) when it cannot.
std::string read_text_file(const std::string& path, std::size_t max_bytes);

} // namespace vo::cli
