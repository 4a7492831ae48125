#include "oracle/oracle_image.h"

#include "core/check.h"
#include "core/parallel.h"

namespace vo {

OracleImage oracle_image(const PixelLists& lists, const Camera& camera, const TransferFunction& tf,
                         const Integrator& integrator, unsigned threads) {
    VO_CHECK(lists.width == camera.width() && lists.height == camera.height());
    integrator.validate();
    OracleImage img;
    img.width = lists.width, img.height = lists.height;
    img.pixels.resize(static_cast<std::size_t>(img.width) * static_cast<std::size_t>(img.height));
    parallel_for(static_cast<std::size_t>(img.height), threads,
                 [&](std::size_t b, std::size_t e, unsigned) {
                     for (std::size_t j = b; j < e; ++j) {
                         for (int i = 0; i < img.width; ++i) {
                             double dir_len = length(camera.pixel_ray(i, static_cast<int>(j)).dir);
                             auto segs = lists.pixel(i, static_cast<int>(j));
                             SegmentRGBA c;
                             for (std::size_t k = segs.size(); k-- > 0;) {
                                 const CellSegment& s = segs[k];
                                 double len = (s.t_out - s.t_in) * dir_len;
                                 c = over(integrator(tf, s.s_in, s.s_out, len > 0 ? len : 0.0), c);
                             }
                             img.pixels[j * static_cast<std::size_t>(img.width) +
                                        static_cast<std::size_t>(i)] = c;
                         }
                     }
                 });
    return img;
}

} // namespace vo
