#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include "sph/shape.hpp"

namespace sph {
namespace {

TEST(ShapeBox, HalfOpenContainment) {
  const auto box = make_box<2>(Vec2(0.0, 0.0), Vec2(1.0, 2.0));
  EXPECT_TRUE(box->contains(Vec2(0.0, 0.0)));  // lower faces are in
  EXPECT_TRUE(box->contains(Vec2(0.5, 1.0)));
  EXPECT_TRUE(box->contains(Vec2(0.999, 1.999)));
  EXPECT_FALSE(box->contains(Vec2(1.0, 1.0)));  // upper faces are out
  EXPECT_FALSE(box->contains(Vec2(0.5, 2.0)));
  EXPECT_FALSE(box->contains(Vec2(-1e-12, 1.0)));
  EXPECT_FALSE(box->contains(Vec2(0.5, -1e-12)));
}

TEST(ShapeBox, SharedFaceBelongsToExactlyOneBox) {
  const auto left = make_box<3>(Vec3(0.0, 0.0, 0.0), Vec3(0.146, 1.0, 1.0));
  const auto right = make_box<3>(Vec3(0.146, 0.0, 0.0), Vec3(0.3, 1.0, 1.0));
  for (int i = 0; i < 10; ++i) {
    const Vec3 p(0.146, 0.1 * i + 0.05, 0.5);
    EXPECT_NE(left->contains(p), right->contains(p)) << p.transpose();
    EXPECT_TRUE(right->contains(p));
  }
}

TEST(ShapeBox, Bounds) {
  const auto box = make_box<3>(Vec3(-1.0, 2.0, 3.0), Vec3(0.0, 2.5, 7.0));
  EXPECT_EQ(box->bounds().lower, Vec3(-1.0, 2.0, 3.0));
  EXPECT_EQ(box->bounds().upper, Vec3(0.0, 2.5, 7.0));
}

TEST(ShapeBox, RejectsEmptyOrInvalidExtent) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_THROW(make_box<2>(Vec2(0, 0), Vec2(1, 0)), std::invalid_argument);  // zero height
  EXPECT_THROW(make_box<2>(Vec2(0, 0), Vec2(-1, 1)), std::invalid_argument);
  EXPECT_THROW(make_box<3>(Vec3(0, 0, 1), Vec3(1, 1, 1)), std::invalid_argument);
  EXPECT_THROW(make_box<2>(Vec2(nan, 0), Vec2(1, 1)), std::invalid_argument);
  EXPECT_THROW(make_box<2>(Vec2(0, 0), Vec2(inf, 1)), std::invalid_argument);
}

TEST(ShapeBoundingBox, ClosedContainsAndMerged) {
  const BoundingBox<2> a{Vec2(0, 0), Vec2(1, 1)};
  const BoundingBox<2> b{Vec2(-2, 0.5), Vec2(0.5, 3)};
  EXPECT_TRUE(a.contains(Vec2(1, 1)));  // closed, unlike make_box
  EXPECT_FALSE(a.contains(Vec2(1.1, 1)));
  const BoundingBox<2> m = a.merged(b);
  EXPECT_EQ(m.lower, Vec2(-2, 0));
  EXPECT_EQ(m.upper, Vec2(1, 3));
}

// A probe grid that includes points exactly on the edges of the unit square.
std::vector<Vec2> probe_grid() {
  std::vector<Vec2> points;
  for (int i = -2; i <= 10; ++i)
    for (int j = -2; j <= 10; ++j) points.emplace_back(0.125 * i, 0.125 * j);
  return points;
}

TEST(ShapePolygon, AxisAlignedSquareMatchesBoxIncludingEdges) {
  const auto box = make_box<2>(Vec2(0, 0), Vec2(1, 1));
  const auto ccw = make_polygon({{0, 0}, {1, 0}, {1, 1}, {0, 1}});
  const auto cw = make_polygon({{0, 0}, {0, 1}, {1, 1}, {1, 0}});
  for (const Vec2& p : probe_grid()) {
    EXPECT_EQ(ccw->contains(p), box->contains(p)) << p.transpose();
    EXPECT_EQ(cw->contains(p), box->contains(p)) << p.transpose();
  }
}

TEST(ShapePolygon, ConcaveLShapeBothOrientations) {
  // L: the unit square without its upper-right quarter [0.5,1) x [0.5,1).
  std::vector<Vec2> l_shape = {{0, 0}, {1, 0}, {1, 0.5}, {0.5, 0.5}, {0.5, 1}, {0, 1}};
  const auto ccw = make_polygon(l_shape);
  const auto cw = make_polygon(std::vector<Vec2>(l_shape.rbegin(), l_shape.rend()));
  for (const auto& shape : {ccw, cw}) {
    EXPECT_TRUE(shape->contains(Vec2(0.25, 0.25)));
    EXPECT_TRUE(shape->contains(Vec2(0.75, 0.25)));
    EXPECT_TRUE(shape->contains(Vec2(0.25, 0.75)));
    EXPECT_FALSE(shape->contains(Vec2(0.75, 0.75)));  // the notch
    EXPECT_FALSE(shape->contains(Vec2(1.5, 0.25)));
    EXPECT_FALSE(shape->contains(Vec2(-0.1, 0.75)));
  }
  for (const Vec2& p : probe_grid()) EXPECT_EQ(ccw->contains(p), cw->contains(p)) << p.transpose();
  EXPECT_EQ(ccw->bounds().lower, Vec2(0, 0));
  EXPECT_EQ(ccw->bounds().upper, Vec2(1, 1));
}

TEST(ShapePolygon, RepeatedClosingVertexIsHarmless) {
  const auto open = make_polygon({{0, 0}, {2, 0}, {0, 1}});
  const auto closed = make_polygon({{0, 0}, {2, 0}, {0, 1}, {0, 0}});
  for (const Vec2& p : probe_grid()) EXPECT_EQ(open->contains(p), closed->contains(p));
}

TEST(ShapePolygon, SharedDiagonalEdgeBelongsToExactlyOnePolygon) {
  // The unit square split along its diagonal, the halves given in opposite orientations.
  const auto lower = make_polygon({{0, 0}, {1, 0}, {1, 1}});
  const auto upper = make_polygon({{0, 0}, {0, 1}, {1, 1}});
  for (int i = 1; i < 50; ++i) {
    const double t = i / 49.3;  // not representable: exercises round-off on the edge
    const Vec2 p(t, t);
    EXPECT_NE(lower->contains(p), upper->contains(p)) << t;
  }
}

TEST(ShapePolygon, RejectsDegenerateInput) {
  EXPECT_THROW(make_polygon({{0, 0}, {1, 0}}), std::invalid_argument);
  EXPECT_THROW(make_polygon({}), std::invalid_argument);
  EXPECT_THROW(make_polygon({{0, 0}, {1, 1}, {2, 2}}), std::invalid_argument);  // collinear
  EXPECT_THROW(make_polygon({{0.1, 0.1}, {0.3, 0.3}, {0.7, 0.7}}), std::invalid_argument);
  EXPECT_THROW(make_polygon({{0, 0}, {0, 0}, {0, 0}}), std::invalid_argument);
  EXPECT_THROW(make_polygon({{0, 0}, {1, 0}, {std::nan(""), 1}}), std::invalid_argument);
}

TEST(ShapeUnion, ContainsEitherPartAndMergesBounds) {
  const auto u = make_union<2>(
      {make_box<2>(Vec2(0, 0), Vec2(1, 1)), make_box<2>(Vec2(0.5, 0.5), Vec2(2, 1.5))});
  EXPECT_TRUE(u->contains(Vec2(0.25, 0.25)));
  EXPECT_TRUE(u->contains(Vec2(0.75, 0.75)));  // in both
  EXPECT_TRUE(u->contains(Vec2(1.75, 1.25)));
  EXPECT_FALSE(u->contains(Vec2(1.75, 0.25)));
  EXPECT_FALSE(u->contains(Vec2(0.25, 1.25)));
  EXPECT_EQ(u->bounds().lower, Vec2(0, 0));
  EXPECT_EQ(u->bounds().upper, Vec2(2, 1.5));
}

TEST(ShapeUnion, RejectsEmptyAndNull) {
  EXPECT_THROW(make_union<2>({}), std::invalid_argument);
  EXPECT_THROW(make_union<3>({nullptr}), std::invalid_argument);
}

TEST(ShapeSubtraction, RemovesHolesKeepsBaseBounds) {
  const auto base = make_box<3>(Vec3(0, 0, 0), Vec3(1, 1, 1));
  const auto s =
      make_subtraction<3>(base, {make_box<3>(Vec3(0.25, 0.25, 0.25), Vec3(0.75, 0.75, 2)),
                                 make_box<3>(Vec3(-1, -1, -1), Vec3(0.1, 0.1, 0.1))});
  EXPECT_TRUE(s->contains(Vec3(0.1, 0.5, 0.5)));
  EXPECT_FALSE(s->contains(Vec3(0.5, 0.5, 0.5)));
  EXPECT_FALSE(s->contains(Vec3(0.5, 0.5, 0.9)));
  EXPECT_FALSE(s->contains(Vec3(0.05, 0.05, 0.05)));
  EXPECT_TRUE(s->contains(Vec3(0.75, 0.5, 0.5)));  // hole's upper face belongs to the base
  EXPECT_EQ(s->bounds().lower, base->bounds().lower);
  EXPECT_EQ(s->bounds().upper, base->bounds().upper);
  const auto nothing_removed = make_subtraction<3>(base, {});
  EXPECT_TRUE(nothing_removed->contains(Vec3(0.5, 0.5, 0.5)));
}

TEST(ShapeSubtraction, RejectsNull) {
  const auto box = make_box<2>(Vec2(0, 0), Vec2(1, 1));
  EXPECT_THROW(make_subtraction<2>(nullptr, {box}), std::invalid_argument);
  EXPECT_THROW(make_subtraction<2>(box, {nullptr}), std::invalid_argument);
}

TEST(ShapeBoxShell, ClosedAndOpenTop) {
  const Vec2 lo(0, 0), hi(1, 0.5);
  const auto closed = make_box_shell<2>(lo, hi, 0.3, false);
  const auto open = make_box_shell<2>(lo, hi, 0.3, true);
  for (const auto& shell : {closed, open}) {
    EXPECT_FALSE(shell->contains(Vec2(0.5, 0.25)));    // interior
    EXPECT_TRUE(shell->contains(Vec2(0.5, -0.1)));     // floor
    EXPECT_TRUE(shell->contains(Vec2(-0.1, 0.25)));    // left wall
    EXPECT_TRUE(shell->contains(Vec2(1.0, 0.25)));     // inner upper x face is wall
    EXPECT_FALSE(shell->contains(Vec2(-0.31, 0.25)));  // beyond the thickness
  }
  EXPECT_TRUE(closed->contains(Vec2(0.5, 0.6)));  // lid
  EXPECT_FALSE(open->contains(Vec2(0.5, 0.6)));
  EXPECT_FALSE(open->contains(Vec2(-0.1, 0.5)));  // side walls end at the inner top
  EXPECT_TRUE(open->contains(Vec2(-0.1, 0.49)));
  // 0.5 + 0.3 and 1 + 0.3 need not round to the literals 0.8 and 1.3.
  EXPECT_DOUBLE_EQ(open->bounds().upper.x(), 1.3);
  EXPECT_EQ(open->bounds().upper.y(), 0.5);  // exactly the inner top
  EXPECT_DOUBLE_EQ(closed->bounds().upper.y(), 0.8);
}

TEST(ShapeBoxShell, RejectsBadThickness) {
  EXPECT_THROW(make_box_shell<3>(Vec3(0, 0, 0), Vec3(1, 1, 1), 0.0, false), std::invalid_argument);
  EXPECT_THROW(make_box_shell<3>(Vec3(0, 0, 0), Vec3(1, 1, 1), -0.1, true), std::invalid_argument);
  EXPECT_THROW(make_box_shell<2>(Vec2(0, 0), Vec2(0, 1), 0.1, true), std::invalid_argument);
}

// The circle's particles lie on rings at radius - (k + 1/2) dx, all inside the circle, each for
// an area of about dx^2: their count is the disc's area over dx^2 to within the rounding of the
// rings' point counts (half a point per ring) and the centre particle.
TEST(ShapeCircle, BodyFittedRingsAtHalfASpacingInside) {
  const Vec2 centre(0.2, 0.2);
  const double radius = 0.05, dx = 0.01;
  const auto circle = make_circle(centre, radius);
  const auto points = circle->fitted_points(dx);
  ASSERT_TRUE(points.has_value());
  int outer_ring = 0;
  for (const Vec2& p : *points) {
    const double r = (p - centre).norm();
    EXPECT_TRUE(circle->contains(p));
    const double depth = (radius - r) / dx;  // (k + 1/2) for ring k, radius / dx at the centre
    const bool on_ring = std::abs(depth - 0.5 - std::round(depth - 0.5)) < 1e-9;
    EXPECT_TRUE(on_ring || r < 1e-12) << r;
    if (std::abs(depth - 0.5) < 1e-9) ++outer_ring;
  }
  EXPECT_EQ(outer_ring, static_cast<int>(std::lround(2.0 * 3.14159265358979 * 0.045 / dx)));
  const double area_in_particles = std::acos(-1.0) * radius * radius / (dx * dx);
  const double rings = std::round(radius / dx);  // 5
  EXPECT_NEAR(static_cast<double>(points->size()), area_in_particles, 0.5 * rings + 1.0);
  // Nearest neighbours are about one spacing apart (no two particles closer than 0.8 dx).
  for (std::size_t a = 0; a < points->size(); ++a)
    for (std::size_t b = a + 1; b < points->size(); ++b)
      EXPECT_GT(((*points)[a] - (*points)[b]).norm(), 0.8 * dx);
}

TEST(ShapeCircle, LatticeShapesAreNotBodyFittedAndBadInputIsRefused) {
  EXPECT_FALSE(make_box<2>(Vec2(0, 0), Vec2(1, 1))->fitted_points(0.1).has_value());
  EXPECT_THROW(make_circle(Vec2(0, 0), 0.0), std::invalid_argument);
  EXPECT_THROW(make_circle(Vec2(0, std::numeric_limits<double>::quiet_NaN()), 1.0),
               std::invalid_argument);
  EXPECT_THROW(make_circle(Vec2(0, 0), 1.0)->fitted_points(0.0), std::invalid_argument);
}

}  // namespace
}  // namespace sph
