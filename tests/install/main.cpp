#include <cstdio>
#include <sort/sxmpvo.h>
#include <visorder/visorder.h>
int main() {
    vo::Mesh m;
    m.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    m.add_cell(vo::CellType::tetra, {0, 1, 2, 3});
    vo::Topology t(m);
    vo::SxmpvoSorter s(t);
    vo::View v;
    v.eye = {0.2, 0.2, 5};
    v.target = {0.2, 0.2, 0};
    v.up = {0, 1, 0};
    auto r = s.sort(vo::Camera(v), {});
    std::printf("order size %zu\n", r.order.size());
}
