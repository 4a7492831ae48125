#pragma once
// The rendered field of a mesh file (SPEC §3), chosen while a reader streams through the file's
// data arrays (internal to lib/mesh/io): only the arrays that can become the field are kept.
#include "mesh/io/scanner.h"
#include "mesh/mesh.h"

#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace vo::io {

enum class Location { point, cell };

class FieldPicker {
  public:
    explicit FieldPicker(std::string wanted) : wanted_(std::move(wanted)) {}

    // Records an array of the file; true when its values must be read and passed to keep().
    // Fails at `at` when the wanted name has more than one component.
    bool wants(const Scanner& at, Location loc, const std::string& name, int64_t components);
    // `values`: one per point, or one per file cell (skipped cells included).
    void keep(Location loc, const std::string& name, std::vector<double> values);
    // Sets mesh.point_scalars, scalar_name and scalar_note; a cell array is averaged to points.
    // Throws InputError (source = mesh.source) when the wanted array is not in the file.
    // Moves the kept values out: call once.
    void apply(Mesh& mesh);

  private:
    struct Kept {
        bool present = false;
        std::string name;
        std::vector<double> values;
    };
    Kept& slot(Location loc) { return loc == Location::point ? point_ : cell_; }

    std::string wanted_;
    Kept point_, cell_;
    std::vector<std::string> seen_;
};

// Averages per-cell values (indexed by file cell id) to points over the stored cells using each
// point; points no stored cell uses get the mean over all stored cells (0 without cells), so
// that they stay inside the field's range. Approximate (floating-point sums in cell order).
std::vector<double> spread_cell_values(const Mesh& mesh, std::span<const double> per_file_cell);

} // namespace vo::io
