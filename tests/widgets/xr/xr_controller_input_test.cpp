// What the controllers do, frame by frame, without a runtime (XrGrab on an XrDocumentTarget,
// XrInput written by hand), against closed forms: which center a hand points at (near the
// tip, else the first on the ray), the ray grab's motion, the hover, one- and two-handed
// world grabs, recentre, the thumbstick's frame steps and radius rate, undo and redo.
#include <gtest/gtest.h>

#include <cmath>

#include "widgets/sample_sequence.h"
#include "widgets/xr/xr_document_target.h"
#include "widgets/xr/xr_grab.h"
#include "widgets/xr/xr_pick.h"
#include "widgets/xr/xr_world_grab.h"

namespace tvm {
namespace {

constexpr double kPeriod = 0.0111;  // seconds per frame of the scripted inputs

RigidPose at(const Eigen::Vector3d& position,
             const Eigen::Quaterniond& orientation = Eigen::Quaterniond::Identity()) {
  return {orientation, position};
}

Points rowsOf(std::initializer_list<Eigen::Vector3f> points) {
  Points p(static_cast<Eigen::Index>(points.size()), 3);
  Eigen::Index i = 0;
  for (const Eigen::Vector3f& x : points)
    p.row(i++) = x.transpose();
  return p;
}

TEST(XrPick, TheNearestCenterWithinReachElseTheFirstOnTheRay) {
  const XrPickSettings settings;  // reach 0.08 m, ray radius 0.02 m
  // The aim at (0, 1, 0) looking along −z.
  const RigidPose aim = at({0, 1, 0});
  const Points centers = rowsOf({{0.05f, 1, -1.5f},  // 0: off the ray by 5 cm
                                 {0, 1.01f, -2},     // 1: on the ray (1 cm off), 2 m out
                                 {0.005f, 1, -1},    // 2: on the ray, 1 m out: the first
                                 {0, 1, 0.5f}});     // 3: behind the hand
  const XrPick ray = pickCenter(centers, Similarity{}, aim, settings);
  EXPECT_EQ(ray.center, 2);
  EXPECT_TRUE(ray.byRay);
  EXPECT_NEAR(ray.distance, 1.0, 1e-6);
  // A center within reach of the tip wins over the ray.
  const Points near = rowsOf({{0.005f, 1, -1}, {0.03f, 1.04f, 0.02f}, {0.0f, 0.95f, 0.0f}});
  const XrPick reached = pickCenter(near, Similarity{}, aim, settings);
  EXPECT_EQ(reached.center, 2);  // 5 cm from the tip (the other 5.4 cm)
  EXPECT_FALSE(reached.byRay);
  // Nothing within reach or on the ray; and no centers at all.
  EXPECT_EQ(pickCenter(rowsOf({{1, 1, -1}}), Similarity{}, aim, settings).center, -1);
  EXPECT_EQ(pickCenter(Points(0, 3), Similarity{}, aim, settings).center, -1);
  // A turned aim and a scene in millimetres, turned and moved: the same center in the room.
  Similarity mm;
  mm.scale = 0.001;
  mm.rotation = Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitY());
  mm.translation = {0.3, 0, -0.4};
  const Eigen::Quaterniond right(Eigen::AngleAxisd(-M_PI / 2, Eigen::Vector3d::UnitY()));
  const RigidPose aimRight = at({0, 1.2, 0}, right);  // looks along +x
  const Eigen::Vector3d target = mm.inverse().apply(Eigen::Vector3d(1.5, 1.2, 0));
  const Points scene = rowsOf({target.cast<float>(), (target * 1.1).cast<float>()});
  const XrPick turned = pickCenter(scene, mm, aimRight, settings);
  EXPECT_EQ(turned.center, 0);
  EXPECT_NEAR(turned.distance, 1.5, 1e-4);
}

TEST(XrWorldGrab, OneHandCarriesTheSceneRigidly) {
  Similarity placed;
  placed.scale = 0.5;
  placed.translation = {0, 0, -1};
  const RigidPose grip = at({0.2, 1, -0.4});
  const Eigen::Quaterniond turn(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY()));
  const RigidPose moved = at({0.2, 1.1, -0.4}, turn);
  const Similarity now = oneHandPlacement(placed, grip, moved);
  // A scene point at the grip stays at the grip; one 1 m along room −z turns to room −x.
  const Eigen::Vector3d atGrip = placed.inverse().apply(grip.position);
  EXPECT_TRUE(now.apply(atGrip).isApprox(moved.position, 1e-12));
  const Eigen::Vector3d ahead = placed.inverse().apply(grip.position + Eigen::Vector3d(0, 0, -1));
  EXPECT_TRUE(now.apply(ahead).isApprox(moved.position + Eigen::Vector3d(-1, 0, 0), 1e-12));
  EXPECT_DOUBLE_EQ(now.scale, 0.5);
}

TEST(XrWorldGrab, TwoHandsScaleAboutTheirMidpointAndTurnAboutTheVertical) {
  Similarity placed;
  placed.scale = 1;
  placed.translation = {0, 0, -1.2};
  const Eigen::Vector3d l0(-0.2, 1, -0.5), r0(0.2, 1, -0.5);
  // Twice as far apart: twice the size, the midpoint fixed.
  const Similarity wider = twoHandPlacement(placed, l0, r0, {-0.4, 1, -0.5}, {0.4, 1, -0.5});
  EXPECT_DOUBLE_EQ(wider.scale, 2);
  const Eigen::Vector3d mid(0, 1, -0.5);
  const Eigen::Vector3d atMid = placed.inverse().apply(mid);
  EXPECT_TRUE(wider.apply(atMid).isApprox(mid, 1e-12));
  // A point 0.1 m right of the middle is now 0.2 m right of it.
  const Eigen::Vector3d side = placed.inverse().apply(mid + Eigen::Vector3d(0.1, 0, 0));
  EXPECT_TRUE(wider.apply(side).isApprox(mid + Eigen::Vector3d(0.2, 0, 0), 1e-12));
  // The line between the hands turned 90° about +y (x → −z), the hands raised 0.3 m (the
  // height of the line does not tip the scene), same distance: a quarter turn, no scale.
  const Similarity turned = twoHandPlacement(placed, l0, r0, {0, 1.3, -0.3}, {0, 1.3, -0.7});
  EXPECT_NEAR(turned.scale, 1, 1e-12);
  const Eigen::Vector3d newMid(0, 1.3, -0.5);
  EXPECT_TRUE(turned.apply(atMid).isApprox(newMid, 1e-12));
  EXPECT_TRUE(turned.apply(side).isApprox(newMid + Eigen::Vector3d(0, 0, -0.1), 1e-12))
      << turned.apply(side).transpose();
}

// A document of spheres, and a hand-written input stream for XrGrab.
struct Hands {
  std::unique_ptr<EditDocument> document;
  XrDocumentTarget target;
  int pulses = 0, recentred = 0;
  XrGrab grab;
  Similarity placement;  // scene units are room metres, unmoved
  XrInput input;
  Hands()
      : document(makeDocument()),
        target(*document),
        grab(target, {[this](Hand, float, double) { ++pulses; }, [this] { ++recentred; }}) {}
  static std::unique_ptr<EditDocument> makeDocument() {
    test::SphereSequenceOptions options;
    options.frames = 3;
    options.centers = 12;
    return std::make_unique<EditDocument>(
        std::make_unique<EditSession>(test::makeSphereSequence(options)));
  }
  XrHandState& right() { return input.hands[1]; }
  XrHandState& left() { return input.hands[0]; }
  void step(int frames = 1) {
    for (int i = 0; i < frames; ++i) {
      grab.onInput(input, placement);
      ++input.frame;
      input.seconds += kPeriod;
    }
  }
  Eigen::Vector3d center(int k) const {
    return document->session().centers(0).row(k).transpose().cast<double>();
  }
};

TEST(XrGrab, TheRayGrabsAFarCenterAndSwingsItAboutTheHand) {
  Hands h;
  const int k = 5;
  const Eigen::Vector3d c = h.center(k);
  // The hand 1.5 m in front of the center (+z of it), aiming at it along −z.
  const RigidPose hand = at(c + Eigen::Vector3d(0, 0, 1.5));
  h.right().tracked = true;
  h.right().grip = h.right().aim = hand;
  h.step(2);
  EXPECT_EQ(h.grab.pointed(Hand::Right).center, k);
  EXPECT_TRUE(h.grab.pointed(Hand::Right).byRay);
  EXPECT_NEAR(h.grab.pointed(Hand::Right).distance, 1.5, 1e-6);
  EXPECT_EQ(h.target.hovered(), k);  // the falloff colours show around it
  h.right().trigger = 1;
  h.step();
  ASSERT_TRUE(h.grab.isGrabbing());
  EXPECT_EQ(h.grab.grabbedCenter(), k);
  EXPECT_EQ(h.pulses, 1);
  // The hand turns 10° about +y where it is: the far center swings on a 1.5 m arm.
  const Eigen::Quaterniond turn(Eigen::AngleAxisd(10 * M_PI / 180, Eigen::Vector3d::UnitY()));
  h.right().grip = h.right().aim = at(hand.position, turn);
  h.step();
  const Eigen::Vector3d swung = hand.position + turn * (c - hand.position);
  const Eigen::Vector3d previewed = h.document->previewCenters().row(k).transpose().cast<double>();
  EXPECT_LT((previewed - swung).norm(), 1e-5)
      << previewed.transpose() << " vs " << swung.transpose();
  h.right().trigger = 0;
  h.step();
  EXPECT_FALSE(h.grab.isGrabbing());
  EXPECT_EQ(h.document->log().size(), 1u);
  EXPECT_EQ(h.pulses, 2);  // the commit was done on return
  // Pointing away: nothing hovered.
  h.right().grip = h.right().aim = at(c + Eigen::Vector3d(5, 0, 1.5));
  h.step();
  EXPECT_EQ(h.target.hovered(), -1);
  // The primary button undoes, the secondary redoes (edges only).
  h.right().primary = true;
  h.step(3);
  EXPECT_TRUE(h.document->log().empty());
  h.right().primary = false;
  h.right().secondary = true;
  h.step(3);
  EXPECT_EQ(h.document->log().size(), 1u);
}

TEST(XrGrab, SqueezingBothHandsScalesTheWorld) {
  Hands h;
  h.placement.translation = {0, 0, -1};
  const Similarity before = h.placement;
  h.left().tracked = h.right().tracked = true;
  h.left().grip.position = {-0.2, 1, -0.5};
  h.right().grip.position = {0.2, 1, -0.5};
  h.step();
  h.left().squeeze = h.right().squeeze = 1;  // both at once
  h.step();
  h.left().grip.position = {-0.3, 1, -0.5};
  h.right().grip.position = {0.3, 1, -0.5};
  h.step();
  EXPECT_TRUE(h.grab.isHoldingWorld());
  const Similarity expected =
      twoHandPlacement(before, {-0.2, 1, -0.5}, {0.2, 1, -0.5}, {-0.3, 1, -0.5}, {0.3, 1, -0.5});
  EXPECT_NEAR(h.placement.scale, 1.5, 1e-12);
  EXPECT_TRUE(h.placement.translation.isApprox(expected.translation, 1e-12));
  // The left hand lets go: the right one carries the scaled scene on.
  h.left().squeeze = 0;
  h.step();
  h.right().grip.position += Eigen::Vector3d(0, 0.1, 0);
  h.step();
  EXPECT_NEAR(h.placement.scale, 1.5, 1e-12);
  EXPECT_TRUE(
      h.placement.translation.isApprox(expected.translation + Eigen::Vector3d(0, 0.1, 0), 1e-12));
  h.right().squeeze = 0;
  h.step();
  EXPECT_FALSE(h.grab.isHoldingWorld());
}

TEST(XrGrab, TheThumbstickStepsFramesAndScalesTheRadiusAtARate) {
  Hands h;
  h.right().tracked = true;
  Brush brush;
  brush.falloff.radius = 0.5;
  h.target.setStroke(0, brush, {});
  h.step();
  // Right for 5 frames (0.055 s): one step; held 0.3 s more: one more (repeat after 0.25 s).
  h.right().thumbstick = {1, 0};
  h.step(5);
  EXPECT_EQ(h.target.frame(), 1);
  h.right().thumbstick = {0.9f, 0};
  h.step(27);
  EXPECT_EQ(h.target.frame(), 2);
  h.right().thumbstick = {0, 0};
  h.step();
  h.right().thumbstick = {-1, 0};
  h.step(2);
  EXPECT_EQ(h.target.frame(), 1);
  // Up at 0.5 for 40 frames: 2^(0.5 · 40 · period / 1 s).
  h.right().thumbstick = {0, 0};
  h.step();
  h.right().thumbstick = {0, 0.5f};
  h.step(40);
  const double expected = 0.5 * std::exp2(0.5 * 40 * kPeriod);
  EXPECT_NEAR(h.target.brush().falloff.radius, expected, 1e-9 * expected);
  // A thumbstick click recentres, once per click.
  h.right().thumbstick = {0, 0};
  h.right().stickClick = true;
  h.step(4);
  EXPECT_EQ(h.recentred, 1);
}

}  // namespace
}  // namespace tvm
