// The OMPL side of `benches/peers/run.sh`: one planner on one problem, one seed, printed
// as one JSON line. The problem comes from `problem.py` (a flat text form of a
// worlds/*.toml file), so both sides use the same bounds, metric, robot box, obstacles
// and collision resolution. Collision checks are analytic: the robot's box against
// discs (upright cylinders, SE(2)), balls and axis-aligned boxes.
//
// Build: g++ -O2 -std=c++14 -I/usr/include/ompl-1.5 -I/usr/include/eigen3
//            ompl_peers.cpp -lompl -lpthread   (run.sh does it)
// Run:   ompl_peers PROBLEM.txt PLANNER SEED TIME_LIMIT
//        PLANNER is spars, spars2, prm or rrtconnect.

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/base/spaces/SE3StateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/geometric/planners/prm/SPARS.h>
#include <ompl/geometric/planners/prm/SPARStwo.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace ob = ompl::base;
namespace og = ompl::geometric;

// SPARStwo keeps its failure test protected.
struct SparsTwo : og::SPARStwo {
    using og::SPARStwo::SPARStwo;
    bool failed() const { return reachedFailureLimit(); }
};

struct Disc { double x, y, r, zlo, zhi; };
struct Ball { double x, y, z, r; };
struct Box { double c[3], e[3]; };

struct Problem {
    std::string name, space;
    std::vector<std::pair<double, double>> bounds;
    double height = 0.0, rotation_weight = 1.0, resolution = 0.01, delta_fraction = 0.1;
    unsigned max_failures = 1000;
    double half[3] = {0, 0, 0};
    std::vector<Disc> discs;
    std::vector<Ball> balls;
    std::vector<Box> boxes;
    std::vector<double> start, goal;
};

static Problem read_problem(const char *file) {
    Problem p;
    std::ifstream in(file);
    if (!in) throw std::runtime_error(std::string("cannot read ") + file);
    std::string line;
    while (std::getline(in, line)) {
        std::istringstream s(line);
        std::string key;
        s >> key;
        if (key == "name") s >> p.name;
        else if (key == "space") s >> p.space;
        else if (key == "bound") { double lo, hi; s >> lo >> hi; p.bounds.emplace_back(lo, hi); }
        else if (key == "height") s >> p.height;
        else if (key == "rotation_weight") s >> p.rotation_weight;
        else if (key == "resolution") s >> p.resolution;
        else if (key == "delta_fraction") s >> p.delta_fraction;
        else if (key == "max_failures") s >> p.max_failures;
        else if (key == "robot_box") s >> p.half[0] >> p.half[1] >> p.half[2];
        else if (key == "disc") { Disc d; s >> d.x >> d.y >> d.r >> d.zlo >> d.zhi; p.discs.push_back(d); }
        else if (key == "ball") { Ball b; s >> b.x >> b.y >> b.z >> b.r; p.balls.push_back(b); }
        else if (key == "box") {
            Box b; s >> b.c[0] >> b.c[1] >> b.c[2] >> b.e[0] >> b.e[1] >> b.e[2]; p.boxes.push_back(b);
        } else if (key == "start" || key == "goal") {
            std::vector<double> v; double x;
            while (s >> x) v.push_back(x);
            (key == "start" ? p.start : p.goal) = v;
        } else if (!key.empty()) throw std::runtime_error("unknown key " + key);
    }
    return p;
}

static double clamp(double v, double lo, double hi) { return std::max(lo, std::min(hi, v)); }

// The robot's box (half extents h, rotation matrix r: columns are its axes) at position
// p against one axis-aligned box: separating axis test (Ericson, Real-Time Collision
// Detection, 4.4.1) with the obstacle's axes the world's.
static bool obb_hits_aabb(const double p[3], const double r[3][3], const double h[3], const Box &b) {
    double R[3][3], A[3][3], t[3], d[3];
    for (int k = 0; k < 3; ++k) d[k] = b.c[k] - p[k];
    for (int i = 0; i < 3; ++i) {
        t[i] = 0;
        for (int j = 0; j < 3; ++j) {
            R[i][j] = r[j][i];  // robot axis i, component j
            A[i][j] = std::fabs(R[i][j]) + 1e-12;
            t[i] += d[j] * r[j][i];
        }
    }
    const double *a = h, *e = b.e;
    for (int i = 0; i < 3; ++i)
        if (std::fabs(t[i]) > a[i] + e[0] * A[i][0] + e[1] * A[i][1] + e[2] * A[i][2]) return false;
    for (int j = 0; j < 3; ++j)
        if (std::fabs(t[0] * R[0][j] + t[1] * R[1][j] + t[2] * R[2][j]) >
            a[0] * A[0][j] + a[1] * A[1][j] + a[2] * A[2][j] + e[j])
            return false;
    if (std::fabs(t[2] * R[1][0] - t[1] * R[2][0]) > a[1] * A[2][0] + a[2] * A[1][0] + e[1] * A[0][2] + e[2] * A[0][1]) return false;
    if (std::fabs(t[2] * R[1][1] - t[1] * R[2][1]) > a[1] * A[2][1] + a[2] * A[1][1] + e[0] * A[0][2] + e[2] * A[0][0]) return false;
    if (std::fabs(t[2] * R[1][2] - t[1] * R[2][2]) > a[1] * A[2][2] + a[2] * A[1][2] + e[0] * A[0][1] + e[1] * A[0][0]) return false;
    if (std::fabs(t[0] * R[2][0] - t[2] * R[0][0]) > a[0] * A[2][0] + a[2] * A[0][0] + e[1] * A[1][2] + e[2] * A[1][1]) return false;
    if (std::fabs(t[0] * R[2][1] - t[2] * R[0][1]) > a[0] * A[2][1] + a[2] * A[0][1] + e[0] * A[1][2] + e[2] * A[1][0]) return false;
    if (std::fabs(t[0] * R[2][2] - t[2] * R[0][2]) > a[0] * A[2][2] + a[2] * A[0][2] + e[0] * A[1][1] + e[1] * A[1][0]) return false;
    if (std::fabs(t[1] * R[0][0] - t[0] * R[1][0]) > a[0] * A[1][0] + a[1] * A[0][0] + e[1] * A[2][2] + e[2] * A[2][1]) return false;
    if (std::fabs(t[1] * R[0][1] - t[0] * R[1][1]) > a[0] * A[1][1] + a[1] * A[0][1] + e[0] * A[2][2] + e[2] * A[2][0]) return false;
    if (std::fabs(t[1] * R[0][2] - t[0] * R[1][2]) > a[0] * A[1][2] + a[1] * A[0][2] + e[0] * A[2][1] + e[1] * A[2][0]) return false;
    return true;
}

// The robot's box against a ball: the closest point of the box to the centre.
static bool obb_hits_ball(const double p[3], const double r[3][3], const double h[3], const Ball &b) {
    const double d[3] = {b.x - p[0], b.y - p[1], b.z - p[2]};
    double dist2 = 0;
    for (int i = 0; i < 3; ++i) {
        const double local = d[0] * r[0][i] + d[1] * r[1][i] + d[2] * r[2][i];
        const double out = local - clamp(local, -h[i], h[i]);
        dist2 += out * out;
    }
    return dist2 < b.r * b.r;
}

static bool pose_free(const Problem &pb, const double p[3], const double r[3][3]) {
    for (const Box &b : pb.boxes)
        if (obb_hits_aabb(p, r, pb.half, b)) return false;
    for (const Ball &b : pb.balls)
        if (obb_hits_ball(p, r, pb.half, b)) return false;
    for (const Disc &d : pb.discs) {
        // Upright cylinder against a box turning about z only (SE(2)): a disc against a
        // rectangle, when the heights overlap.
        if (p[2] + pb.half[2] <= d.zlo || p[2] - pb.half[2] >= d.zhi) continue;
        const double dx = d.x - p[0], dy = d.y - p[1];
        const double lx = dx * r[0][0] + dy * r[1][0], ly = dx * r[0][1] + dy * r[1][1];
        const double ox = lx - clamp(lx, -pb.half[0], pb.half[0]);
        const double oy = ly - clamp(ly, -pb.half[1], pb.half[1]);
        if (ox * ox + oy * oy < d.r * d.r) return false;
    }
    return true;
}

static void quat_matrix(double x, double y, double z, double w, double r[3][3]) {
    r[0][0] = 1 - 2 * (y * y + z * z); r[0][1] = 2 * (x * y - z * w); r[0][2] = 2 * (x * z + y * w);
    r[1][0] = 2 * (x * y + z * w); r[1][1] = 1 - 2 * (x * x + z * z); r[1][2] = 2 * (y * z - x * w);
    r[2][0] = 2 * (x * z - y * w); r[2][1] = 2 * (y * z + x * w); r[2][2] = 1 - 2 * (x * x + y * y);
}

int main(int argc, char **argv) {
    if (argc != 5) {
        std::cerr << "usage: ompl_peers PROBLEM.txt spars|spars2|prm|rrtconnect SEED TIME_LIMIT\n";
        return 2;
    }
    try {
        const Problem pb = read_problem(argv[1]);
        const std::string planner_name = argv[2];
        ompl::RNG::setSeed(std::stoul(argv[3]));
        const double time_limit = std::stod(argv[4]);
        ompl::msg::setLogLevel(ompl::msg::LOG_NONE);

        ob::StateSpacePtr space;
        ob::RealVectorBounds bounds(pb.space == "se2" ? 2 : 3);
        for (size_t k = 0; k < pb.bounds.size(); ++k) {
            bounds.setLow(k, pb.bounds[k].first);
            bounds.setHigh(k, pb.bounds[k].second);
        }
        if (pb.space == "se2") {
            auto se2 = std::make_shared<ob::SE2StateSpace>();
            se2->setBounds(bounds);
            // Distance ‖Δp‖ + w |Δθ|, as ours.
            se2->setSubspaceWeight(1, pb.rotation_weight);
            space = se2;
        } else if (pb.space == "se3") {
            auto se3 = std::make_shared<ob::SE3StateSpace>();
            se3->setBounds(bounds);
            // OMPL's SO(3) distance is the quaternion half-angle: weight 2w gives w per
            // radian of rotation angle, as ours.
            se3->setSubspaceWeight(1, 2.0 * pb.rotation_weight);
            space = se3;
        } else {
            throw std::runtime_error("space must be se2 or se3, got " + pb.space);
        }
        auto si = std::make_shared<ob::SpaceInformation>(space);
        const bool planar = pb.space == "se2";
        si->setStateValidityChecker([&pb, planar, &si](const ob::State *s) {
            if (!si->satisfiesBounds(s)) return false;
            double p[3], r[3][3];
            if (planar) {
                const auto *q = s->as<ob::SE2StateSpace::StateType>();
                const double c = std::cos(q->getYaw()), n = std::sin(q->getYaw());
                p[0] = q->getX(); p[1] = q->getY(); p[2] = pb.height;
                const double m[3][3] = {{c, -n, 0}, {n, c, 0}, {0, 0, 1}};
                std::copy(&m[0][0], &m[0][0] + 9, &r[0][0]);
            } else {
                const auto *q = s->as<ob::SE3StateSpace::StateType>();
                p[0] = q->getX(); p[1] = q->getY(); p[2] = q->getZ();
                const auto &o = q->rotation();
                quat_matrix(o.x, o.y, o.z, o.w, r);
            }
            return pose_free(pb, p, r);
        });
        si->setStateValidityCheckingResolution(pb.resolution);
        si->setup();

        auto set_state = [&](ob::ScopedState<> &st, const std::vector<double> &v) {
            if (planar) {
                auto *q = st->as<ob::SE2StateSpace::StateType>();
                q->setXY(v.at(0), v.at(1));
                q->setYaw(v.at(2));
            } else {
                auto *q = st->as<ob::SE3StateSpace::StateType>();
                q->setXYZ(v.at(0), v.at(1), v.at(2));
                q->rotation().x = v.at(3); q->rotation().y = v.at(4);
                q->rotation().z = v.at(5); q->rotation().w = v.at(6);
            }
        };
        ob::ScopedState<> start(space), goal(space);
        set_state(start, pb.start);
        set_state(goal, pb.goal);
        auto pdef = std::make_shared<ob::ProblemDefinition>(si);
        pdef->setStartAndGoalStates(start, goal);

        ob::PlannerPtr planner;
        og::SPARS *spars = nullptr;
        SparsTwo *spars2 = nullptr;
        if (planner_name == "spars") {
            spars = new og::SPARS(si);
            spars->setSparseDeltaFraction(pb.delta_fraction);
            spars->setMaxFailures(pb.max_failures);
            planner.reset(spars);
        } else if (planner_name == "spars2") {
            spars2 = new SparsTwo(si);
            spars2->setSparseDeltaFraction(pb.delta_fraction);
            spars2->setMaxFailures(pb.max_failures);
            planner.reset(spars2);
        } else if (planner_name == "prm") {
            planner = std::make_shared<og::PRM>(si);
        } else if (planner_name == "rrtconnect") {
            planner = std::make_shared<og::RRTConnect>(si);
        } else {
            throw std::runtime_error("unknown planner " + planner_name);
        }
        planner->setProblemDefinition(pdef);
        planner->setup();

        using clock = std::chrono::steady_clock;
        auto seconds = [](clock::time_point a) {
            return std::chrono::duration<double>(clock::now() - a).count();
        };
        // First path (and, for the roadmap planners, the roadmap it was found on).
        const auto t0 = clock::now();
        const ob::PlannerStatus status = planner->solve(ob::timedPlannerTerminationCondition(time_limit));
        const double first_path_s = seconds(t0);
        const bool solved = status == ob::PlannerStatus::EXACT_SOLUTION;
        double length = -1;
        if (solved) {
            og::PathGeometric path(*pdef->getSolutionPath()->as<og::PathGeometric>());
            og::PathSimplifier(si).simplifyMax(path);
            length = path.length();
        }
        ob::PlannerData data(si);
        planner->getPlannerData(data);
        double vertices = data.numVertices();

        // SPARS and SPARStwo: a fresh planner grows its roadmap until M failures in a row.
        double roadmap_s = -1;
        bool converged = false;
        if (spars || spars2) {
            planner->clear();
            const auto t1 = clock::now();
            auto ptc = ob::timedPlannerTerminationCondition(time_limit);
            if (spars) spars->constructRoadmap(ptc, true);
            else spars2->constructRoadmap(ptc, true);
            roadmap_s = seconds(t1);
            converged = spars ? spars->reachedFailureLimit() : spars2->failed();
            // Sparse vertices (SPARS's milestoneCount() counts its dense graph).
            vertices = spars ? boost::num_vertices(spars->getRoadmap()) : spars2->milestoneCount();
        }
        auto num = [](double v) {
            if (v < 0) return std::string("null");
            char text[32];
            std::snprintf(text, sizeof text, "%.9g", v);
            return std::string(text);
        };
        std::printf(
            "{\"problem\": \"%s\", \"planner\": \"%s\", \"seed\": %s, \"time_s\": %s, "
            "\"roadmap_converged\": %s, \"vertices\": %.0f, \"first_path_s\": %s, \"length\": %s}\n",
            pb.name.c_str(), planner_name.c_str(), argv[3], num(roadmap_s).c_str(),
            converged ? "true" : "false", vertices, solved ? num(first_path_s).c_str() : "null",
            num(length).c_str());
    } catch (const std::exception &e) {
        std::cerr << "Error: " << e.what() << "\n";
        return 1;
    }
    return 0;
}
