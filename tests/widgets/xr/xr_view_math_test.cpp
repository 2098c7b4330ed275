// Pose → camera math against closed forms: glFrustum of the frustum's planes, the inverse of
// a rigid motion written out by hand, gluLookAt of the eye camera in scene coordinates.
#include <gtest/gtest.h>

#include <cmath>

#include "widgets/xr/xr_view_math.h"

namespace tvm {
namespace {

constexpr double kPi = 3.14159265358979323846;

// glFrustum(l, r, b, t, n, f) as the OpenGL 2.1 reference pages give it.
Eigen::Matrix4d glFrustum(double l, double r, double b, double t, double n, double f) {
  Eigen::Matrix4d m;
  m << 2 * n / (r - l), 0, (r + l) / (r - l), 0,  //
      0, 2 * n / (t - b), (t + b) / (t - b), 0,   //
      0, 0, -(f + n) / (f - n), -2 * f * n / (f - n), 0, 0, -1, 0;
  return m;
}

// gluLookAt(eye, eye + direction, up).
Eigen::Matrix4d gluLookAt(const Eigen::Vector3d& eye, const Eigen::Vector3d& direction,
                          const Eigen::Vector3d& up) {
  const Eigen::Vector3d f = direction.normalized();
  const Eigen::Vector3d s = f.cross(up).normalized();
  const Eigen::Vector3d u = s.cross(f);
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.row(0) << s.transpose(), -s.dot(eye);
  m.row(1) << u.transpose(), -u.dot(eye);
  m.row(2) << -f.transpose(), f.dot(eye);
  return m;
}

Eigen::Vector3d ndc(const Eigen::Matrix4d& m, const Eigen::Vector3d& x) {
  const Eigen::Vector4d c = m * x.homogeneous();
  return c.head<3>() / c.w();
}

// A headset's left eye: wider outwards (left) than inwards, more down than up.
const FovAngles kLeftEye{-0.90, 0.70, 0.75, -0.85};

TEST(XrViewMath, ProjectionFromFovEqualsGlFrustumOfTheSamePlanes) {
  for (const double n : {0.05, 0.1, 2.0}) {
    const double f = 100;
    const Eigen::Matrix4d expected =
        glFrustum(n * std::tan(kLeftEye.left), n * std::tan(kLeftEye.right),
                  n * std::tan(kLeftEye.down), n * std::tan(kLeftEye.up), n, f);
    const Eigen::Matrix4d p = projectionFromFov(kLeftEye, n, f);
    EXPECT_TRUE(p.isApprox(expected, 1e-12)) << p << "\nvs\n" << expected;
  }
}

TEST(XrViewMath, FrustumEdgesLandOnTheClipCubeFaces) {
  const Eigen::Matrix4d p = projectionFromFov(kLeftEye, 0.1, 50);
  const double z = -3;  // a point 3 units ahead
  EXPECT_NEAR(ndc(p, {-z * std::tan(kLeftEye.left), 0, z}).x(), -1, 1e-12);
  EXPECT_NEAR(ndc(p, {-z * std::tan(kLeftEye.right), 0, z}).x(), 1, 1e-12);
  EXPECT_NEAR(ndc(p, {0, -z * std::tan(kLeftEye.up), z}).y(), 1, 1e-12);
  EXPECT_NEAR(ndc(p, {0, -z * std::tan(kLeftEye.down), z}).y(), -1, 1e-12);
  EXPECT_NEAR(ndc(p, {0, 0, -0.1}).z(), -1, 1e-12);
  EXPECT_NEAR(ndc(p, {0, 0, -50}).z(), 1, 1e-12);
  // Asymmetric: the view axis is not the image's middle.
  EXPECT_GT(std::abs(ndc(p, {0, 0, z}).x()), 0.05);
}

TEST(XrViewMath, ViewMatrixIsTheInverseOfThePose) {
  // Turned 90° left (about +y) and standing at (1, 1.6, 2): what is 2 m ahead of the eye
  // (along the room's −x) is at (0, 0, −2) in eye space; the eye's right (+x) is the room's
  // −z, its up the room's +y.
  RigidPose eye;
  eye.orientation = Eigen::AngleAxisd(kPi / 2, Eigen::Vector3d::UnitY());
  eye.position = {1, 1.6, 2};
  const Eigen::Matrix4d v = viewMatrix(eye);
  EXPECT_TRUE((v * Eigen::Vector4d(-1, 1.6, 2, 1)).isApprox(Eigen::Vector4d(0, 0, -2, 1), 1e-12));
  EXPECT_TRUE((v * Eigen::Vector4d(1, 1.6, 1, 1)).isApprox(Eigen::Vector4d(1, 0, 0, 1), 1e-12));
  EXPECT_TRUE((v * Eigen::Vector4d(1, 2.6, 2, 1)).isApprox(Eigen::Vector4d(0, 1, 0, 1), 1e-12));
}

TEST(XrViewMath, EyeCameraInSceneProjectsLikeTheRoomCamera) {
  RigidPose eye;
  eye.orientation = Eigen::AngleAxisd(0.3, Eigen::Vector3d(0.2, 1, 0.1).normalized());
  eye.position = {0.03, 1.62, 0.4};
  Similarity place;  // a scene in millimetres, turned and moved onto the floor
  place.scale = 0.001;
  place.rotation = Eigen::AngleAxisd(-0.7, Eigen::Vector3d::UnitY());
  place.translation = {0.2, 0.0, -1.1};
  const EyeCamera c = eyeCameraInScene(eye, kLeftEye, place, 0.05, 80);
  const Eigen::Matrix4d scene = c.projection * gluLookAt(c.position, c.direction, c.up);
  const Eigen::Matrix4d room =
      projectionFromFov(kLeftEye, 0.05, 80) * viewMatrix(eye) * place.matrix();
  for (const Eigen::Vector3d& x :
       {Eigen::Vector3d(0, 800, 0), Eigen::Vector3d(300, 1500, -200), Eigen::Vector3d(-50, 10, 90)})
    EXPECT_TRUE(ndc(scene, x).isApprox(ndc(room, x), 1e-9)) << x.transpose();
}

TEST(XrViewMath, SimilarityInverseAndComposition) {
  Similarity a{
      2.5, Eigen::Quaterniond(Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitX())), {1, 2, 3}};
  Similarity b{
      0.5, Eigen::Quaterniond(Eigen::AngleAxisd(-1.1, Eigen::Vector3d::UnitZ())), {-1, 0, 4}};
  const Eigen::Vector3d x(0.3, -0.7, 2);
  EXPECT_TRUE(a.inverse().apply(a.apply(x)).isApprox(x, 1e-12));
  EXPECT_TRUE((a * b).apply(x).isApprox(a.apply(b.apply(x)), 1e-12));
  EXPECT_TRUE((a.matrix() * x.homogeneous()).head<3>().isApprox(a.apply(x), 1e-12));
}

}  // namespace
}  // namespace tvm
