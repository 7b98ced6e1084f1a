// bench_bullet_settle — the Bullet peer of `packoracle settle` (issue #10, "diff3d and the Bullet
// peer"; docs/results.md §6.1). The stack scenes of bench_certify3d (16 ETH, 60 EPFL stones) are
// settled (a) exactly by packoracle settle and (b) by Bullet 3.24 (float build, Debian libbullet-dev):
// one btConvexHullShape per stone (its posed vertices about the exact COM, as floats), static planes
// for the floor and the four walls, gravity 9.81 m/s² in the scene's unit (ETH m, EPFL cm), a FIXED step budget (2 s of
// simulated time; no convergence test). Bullet's final poses are written as scene documents: the
// quaternion and origin Bullet holds (floats, exact as binary64 values), the rotation taken as the
// exact rotation of that quaternion and the translation exact, then judged by diff3d (certify3d's
// exact intersection volumes and drops; pose differences against the exact settle and between runs
// with different step sizes / a repeated run). Bullet's discrete world is single-threaded here.
//
// Usage: bench_bullet_settle [--data DIR] [--out DIR] [--seconds S] [--only eth16|epfl60]
#if __has_include(<btBulletDynamicsCommon.h>) && defined(PACKORACLE_HAVE_BULLET)
#include <btBulletDynamicsCommon.h>
#define HAVE_BULLET 1
#endif

#include <chrono>
#include <cstring>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>

#include "benchmarks/stack_scene.hpp"
#include "packoracle/diff3d.hpp"
#include "packoracle/settle3d.hpp"
#include "packoracle/settle_json.hpp"

using namespace packoracle;
namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

#ifdef HAVE_BULLET
namespace {

double secs(Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double>(b - a).count(); }
Rational exact(double d) { return Rational(d); }

struct BulletPose {
  std::vector<std::array<float, 4>> q;  // w, x, y, z
  std::vector<std::array<float, 3>> o;
};

// Settles `scene` with Bullet: `steps` fixed steps of dt (no substeps).
BulletPose bullet_settle(const Scene& scene, double dt, int steps, double g) {
  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher(&config);
  btDbvtBroadphase broadphase;
  btSequentialImpulseConstraintSolver solver;
  btDiscreteDynamicsWorld world(&dispatcher, &broadphase, &solver, &config);
  world.setGravity(btVector3(0, 0, btScalar(-g)));
  std::vector<std::unique_ptr<btCollisionShape>> shapes;
  std::vector<std::unique_ptr<btDefaultMotionState>> states;
  std::vector<std::unique_ptr<btRigidBody>> bodies;
  auto add_plane = [&](btVector3 n, double c) {
    shapes.push_back(std::make_unique<btStaticPlaneShape>(n, btScalar(c)));
    states.push_back(std::make_unique<btDefaultMotionState>());
    bodies.push_back(std::make_unique<btRigidBody>(0, states.back().get(), shapes.back().get()));
    world.addRigidBody(bodies.back().get());
  };
  const Box3& b = scene.box;
  add_plane({0, 0, 1}, to_double(b.min.z));
  add_plane({1, 0, 0}, to_double(b.min.x));
  add_plane({-1, 0, 0}, -to_double(b.max.x));
  add_plane({0, 1, 0}, to_double(b.min.y));
  add_plane({0, -1, 0}, -to_double(b.max.y));
  std::vector<btRigidBody*> stones;
  for (const SceneStone& s : scene.stones) {
    const Point3 c = center_of_mass(s.placed);
    auto hull = std::make_unique<btConvexHullShape>();
    for (const Point3& v : s.placed.vertices)
      hull->addPoint(btVector3(btScalar(to_double(v.x - c.x)), btScalar(to_double(v.y - c.y)), btScalar(to_double(v.z - c.z))), false);
    hull->recalcLocalAabb();
    hull->setMargin(0);  // Bullet's default 0.04 margin would hold stones 0.04 apart
    const btScalar mass = btScalar(to_double(mesh_volume(s.placed)));
    btVector3 inertia;
    hull->calculateLocalInertia(mass, inertia);
    btTransform t;
    t.setIdentity();
    t.setOrigin(btVector3(btScalar(to_double(c.x)), btScalar(to_double(c.y)), btScalar(to_double(c.z))));
    states.push_back(std::make_unique<btDefaultMotionState>(t));
    btRigidBody::btRigidBodyConstructionInfo info(mass, states.back().get(), hull.get(), inertia);
    info.m_friction = btScalar(0.6);
    bodies.push_back(std::make_unique<btRigidBody>(info));
    bodies.back()->setActivationState(DISABLE_DEACTIVATION);  // the whole budget, no sleeping
    world.addRigidBody(bodies.back().get());
    stones.push_back(bodies.back().get());
    shapes.push_back(std::move(hull));
  }
  for (int k = 0; k < steps; ++k) world.stepSimulation(btScalar(dt), 0, btScalar(dt));
  BulletPose out;
  for (btRigidBody* r : stones) {
    const btTransform& t = r->getCenterOfMassTransform();
    const btQuaternion q = t.getRotation();
    out.q.push_back({q.w(), q.x(), q.y(), q.z()});
    out.o.push_back({t.getOrigin().x(), t.getOrigin().y(), t.getOrigin().z()});
  }
  for (btRigidBody* r : stones) world.removeRigidBody(r);
  for (std::size_t i = 0; i < 5; ++i) world.removeRigidBody(bodies[i].get());
  return out;
}

// The scene with Bullet's poses: rotation = the exact rotation M(q)/|q|² of Bullet's float quaternion,
// translation such that the exact initial COM goes to Bullet's origin: t = o + R (t0 − c0).
Scene with_bullet_poses(const Scene& initial, const BulletPose& bp) {
  Scene s = initial;
  for (std::size_t i = 0; i < s.stones.size(); ++i) {
    SceneStone& st = s.stones[i];
    const Point3 c0 = center_of_mass(initial.stones[i].placed);
    const Rational w = exact(bp.q[i][0]), x = exact(bp.q[i][1]), y = exact(bp.q[i][2]), z = exact(bp.q[i][3]);
    const Rational n = w * w + x * x + y * y + z * z;
    Pose p;
    p.kind = Pose::Kind::quaternion;
    p.quaternion = {w, x, y, z};
    p.rotation = {{{(w * w + x * x - y * y - z * z) / n, 2 * (x * y - w * z) / n, 2 * (x * z + w * y) / n},
                   {2 * (x * y + w * z) / n, (w * w - x * x + y * y - z * z) / n, 2 * (y * z - w * x) / n},
                   {2 * (x * z - w * y) / n, 2 * (y * z + w * x) / n, (w * w - x * x - y * y + z * z) / n}}};
    const Point3 d{initial.stones[i].pose.translation.x - c0.x, initial.stones[i].pose.translation.y - c0.y,
                   initial.stones[i].pose.translation.z - c0.z};
    const Point3 rd = apply(Pose{Pose::Kind::matrix, {}, p.rotation, Point3{0, 0, 0}}, d);
    p.translation = {exact(bp.o[i][0]) + rd.x, exact(bp.o[i][1]) + rd.y, exact(bp.o[i][2]) + rd.z};
    assess_rigidity(p);
    st.pose = p;
    st.placed = posed(s.meshes[st.mesh_index], p);
  }
  return s;
}

std::string num(double v) {
  std::ostringstream o;
  o << std::setprecision(3) << v;
  return o.str();
}

void row(const std::string& name, const std::string& run, double seconds, const Scene& s, const Diff3dReport& r,
         const Diff3dReport* vs_exact, const Diff3dReport* vs_run) {
  Rational low = s.box.max.z;  // the lowest stone point: below the floor z = 0 = sunk into it
  for (const SceneStone& st : s.stones) low = std::min(low, bounding_box(st.placed).min.z);
  std::cout << "| " << name << " | " << run << " | " << num(seconds) << " | " << r.overlapping_pairs << " | "
            << num(to_double(r.interpenetration_total)) << " / " << num(to_double(r.interpenetration_max)) << " | "
            << r.stones_with_drop << " (max " << num(to_double(r.drop_max)) << ") | " << r.stones_falling << " | " << r.outside
            << " | " << (vs_exact ? num(to_double(vs_exact->displacement_max)) : std::string("-")) << " | "
            << (vs_run ? (vs_run->poses_identical ? std::string("identical") : "differ (max " + num(to_double(vs_run->displacement_max)) + ")")
                       : std::string("-"))
            << " | " << num(to_double(low)) << " | " << (r.at_rest ? "yes" : "no") << " |" << std::endl;
}

void run_scene(const std::string& name, const std::vector<std::string>& files, int cols, const Rational& lift, const Rational& wall,
           double sim_seconds, double g, const fs::path& out) {
  if (files.empty()) {
    std::cout << name << ": data not found, skipped\n";
    return;
  }
  const Scene initial = read_scene_json(parse_json_exact(bench::stack_scene_json(files, cols, lift, wall), name), "");
  Scene exact_settled = initial;
  auto t0 = Clock::now();
  const SettleReport sr = settle(exact_settled);
  auto t1 = Clock::now();
  const Diff3dReport d_exact = diff3d(exact_settled, nullptr, 2);
  row(name, "packoracle settle (exact, " + std::to_string(sr.rounds) + " rounds)", secs(t0, t1), exact_settled, d_exact, nullptr, nullptr);
  struct Run {
    std::string label;
    double dt;
  };
  const std::vector<Run> runs = {{"Bullet dt 1/240", 1.0 / 240}, {"Bullet dt 1/240 again", 1.0 / 240}, {"Bullet dt 1/120", 1.0 / 120}};
  std::vector<Scene> scenes;
  for (const Run& r : runs) {
    const int steps = static_cast<int>(sim_seconds / r.dt + 0.5);
    auto a = Clock::now();
    const BulletPose bp = bullet_settle(initial, r.dt, steps, g);
    auto b = Clock::now();
    scenes.push_back(with_bullet_poses(initial, bp));
    const Scene& s = scenes.back();
    if (!out.empty()) {
      std::string file = name + "_" + r.label + ".json";
      std::replace(file.begin(), file.end(), ' ', '_');
      std::replace(file.begin(), file.end(), '/', '-');
      std::ofstream(out / file) << dump(scene_document(s, std::string())) << "\n";
    }
    const Diff3dReport d = diff3d(s, &exact_settled, 2);
    const Diff3dReport vs_first = diff3d(s, &scenes.front(), 1);
    row(name, r.label + " (" + std::to_string(steps) + " steps)", secs(a, b), s, d, &d, scenes.size() > 1 ? &vs_first : nullptr);
  }
}

}  // namespace
#endif

int main(int argc, char** argv) {
#ifndef HAVE_BULLET
  (void)argc, (void)argv;
  std::cout << "bench_bullet_settle: built without Bullet (libbullet-dev not found), skipped\n";
  return 77;
#else
  std::string data = PACKORACLE_DATA_DEFAULT;
  if (const char* d = std::getenv("PACKORACLE_DATA")) data = d;
  fs::path out;
  double sim = 2;
  std::string only;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--data") && i + 1 < argc) data = argv[++i];
    else if (!std::strcmp(argv[i], "--out") && i + 1 < argc) out = argv[++i];
    else if (!std::strcmp(argv[i], "--seconds") && i + 1 < argc) sim = std::stod(argv[++i]);
    else if (!std::strcmp(argv[i], "--only") && i + 1 < argc) only = argv[++i];
    else {
      std::cerr << "usage: bench_bullet_settle [--data DIR] [--out DIR] [--seconds S] [--only eth16|epfl60]\n";
      return 2;
    }
  }
  std::cout << "| scene | run | wall s | overlapping pairs | interpenetration total / max stone (exact, as double) | stones with drop > 0 "
               "(max drop) | falling | outside | max displacement vs exact settle | run-to-run | lowest point z (floor 0) | at rest |\n"
               "|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  if (only.empty() || only == "eth16") run_scene("eth16 stack", bench::objs(fs::path(data) / "eth1100_subset", 16), 4, parse_exact("0.05"), 4, sim, 9.81, out);  // metres
  if (only.empty() || only == "epfl60") run_scene("epfl60 stack", bench::objs(fs::path(data) / "stones3d/epfl_stonepacking3d_ex19", 60), 6, parse_exact("0.5"), 60, sim, 981, out);  // centimetres
  return 0;
#endif
}
