#pragma once
// The one concrete Container: every kind (box, polygon, catenary well) is a validated CCW polyline;
// the kinds differ only in how the polyline was made, how they describe themselves and whether an
// analytic shape is attached.
#include <nlohmann/json.hpp>

#include "polyline.hpp"
#include "segment_locator.hpp"
#include "wallbench/geometry/container.hpp"

namespace wallbench::geometry::detail {

class PolylineContainer final : public Container {
 public:
  PolylineContainer(Polyline polyline, std::string kind, nlohmann::json description, std::optional<CatenaryWellShape> shape = std::nullopt);

  bool inside(Point2 p) const override;
  double signed_distance(Point2 p) const override;
  WallPoint closest(Point2 p) const override;
  std::vector<WallSample> sample_by_arc_length(double spacing, double corner_angle_deg = 30.0) const override;
  std::vector<WallSample> sample_by_equal_dx(double dx) const override;
  std::shared_ptr<const Container> offset(double d) const override;
  const std::vector<Point2>& vertices() const override { return pl_.v; }
  std::vector<Corner> corners(double corner_angle_deg = 30.0) const override;
  Point2 lower_left() const override { return pl_.lo; }
  Point2 upper_right() const override { return pl_.hi; }
  double perimeter() const override { return pl_.perimeter; }
  double area() const override { return pl_.area; }
  double lowest_height(Point2 gravity) const override;
  std::optional<CatenaryWellShape> catenary_shape() const override { return shape_; }
  std::string kind() const override { return kind_; }
  nlohmann::json describe() const override { return description_; }

  const Polyline& polyline() const { return pl_; }

 private:
  // Closest point on one segment, with the sign and normal conventions of closest().
  WallPoint closest_on_segment(Point2 p, int segment, Side side) const;

  Polyline pl_;
  SegmentLocator locator_;
  std::string kind_;
  nlohmann::json description_;
  std::optional<CatenaryWellShape> shape_;
  double tiny_;  // lengths below this count as zero (1e-12 of the bounding box size)
};

}  // namespace wallbench::geometry::detail
