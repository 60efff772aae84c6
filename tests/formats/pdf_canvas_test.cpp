#include <cairo.h>
#include <gtest/gtest.h>

#include <memory>

#include "formats/internal/pdf_canvas.h"

namespace tessella::internal {
namespace {

// A 100 × 100 pixel image, one pixel a paper millimetre, white, drawn on by `draw`.
struct Raster {
  std::unique_ptr<cairo_surface_t, decltype(&cairo_surface_destroy)> surface{
      cairo_image_surface_create(CAIRO_FORMAT_RGB24, 100, 100), &cairo_surface_destroy};

  template <typename Draw>
  explicit Raster(Draw draw) {
    cairo_t* cr = cairo_create(surface.get());
    cairo_set_source_rgb(cr, 1, 1, 1);
    cairo_paint(cr);
    cairo_set_antialias(cr, CAIRO_ANTIALIAS_NONE);
    Canvas canvas(cr);
    draw(canvas);
    cairo_destroy(cr);
    cairo_surface_flush(surface.get());
  }
  // Pixels whose red channel is below half: the black ones.
  int dark_pixels() const {
    const unsigned char* data = cairo_image_surface_get_data(surface.get());
    const int stride = cairo_image_surface_get_stride(surface.get());
    int count = 0;
    for (int y = 0; y < 100; ++y)
      for (int x = 0; x < 100; ++x) count += data[y * stride + 4 * x + 2] < 128 ? 1 : 0;
    return count;
  }
};

const Rgb black{0, 0, 0};
const std::vector<PaperPoint> clockwise{{10, 10}, {60, 10}, {10, 60}};         // on paper, y down
const std::vector<PaperPoint> counter_clockwise{{40, 40}, {40, 15}, {15, 40}};  // overlaps the first
const std::vector<PaperPoint> far_away{{70, 70}, {95, 70}, {70, 95}};

TEST(PathBatch, a_batched_fill_is_the_union_of_its_polygons_whatever_their_orientation) {
  const int one = Raster([](Canvas& c) { c.fill_polygon(clockwise, black); }).dark_pixels();
  const int each = Raster([](Canvas& c) {
                     c.fill_polygon(clockwise, black);
                     c.fill_polygon(counter_clockwise, black);
                     c.fill_polygon(far_away, black);
                   }).dark_pixels();
  const int batched = Raster([](Canvas& c) {
                        PathBatch batch;
                        batch.add(clockwise, true);
                        batch.add(counter_clockwise, true);
                        batch.add(far_away, true);
                        c.fill(batch, black);
                      }).dark_pixels();
  EXPECT_NEAR(one, 50 * 50 / 2, 60);  // the triangle's area in pixels, to its rasterised edge
  EXPECT_GT(each, one);
  // Opposite orientations would cancel where they overlap under the nonzero rule: they do not.
  EXPECT_EQ(batched, each);
}

TEST(PathBatch, a_batched_stroke_draws_every_polyline_as_one_stroke_each_would) {
  const auto each = Raster([](Canvas& c) {
                      c.stroke_polyline(clockwise, true, 2.0, black);
                      c.line({5, 90}, {60, 90}, 2.0, black);
                    }).dark_pixels();
  const auto batched = Raster([](Canvas& c) {
                         PathBatch batch;
                         batch.add(clockwise, true);
                         batch.add_line({5, 90}, {60, 90});
                         c.stroke(batch, 2.0, black);
                       }).dark_pixels();
  EXPECT_GT(each, 200);
  EXPECT_EQ(batched, each);
  EXPECT_EQ(Raster([](Canvas& c) { c.stroke(PathBatch{}, 2.0, black); }).dark_pixels(), 0);  // nothing to draw
}

}  // namespace
}  // namespace tessella::internal
