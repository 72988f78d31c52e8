// Tree timings (paper: tree construction 0.06 ms, goal selection 0.08 ms).
// - Tree update at one node: Algorithm 1 lines 4-8 on 6-10 children whose regions were built from a lidar scan
//   of a random forest (the node's children are added, their intersections and edges computed, and they are
//   pruned against a history of 100 visited and dead regions). Target: median <= 50 us.
// - The whole of Algorithm 1 at that node, perception and decomposition included (for reference).
// - Goal selection on a 500-node tree (half of it visited, with its regions in V): from a freshly expanded node,
//   and from a dead end deep in the tree (backtracking). Target: median <= 50 us.
#include <benchmark/benchmark.h>

#include <optional>
#include <random>

#include "ompl_frtree/tree/CostToGoField.h"
#include "ompl_frtree/tree/DynamicTreeUpdate.h"
#include "ompl_frtree/tree/IntermediateGoalSelection.h"
#include "ompl_frtree/tree/RegionGraph.h"
#include "ompl_frtree/world/Lidar.h"

using namespace ompl_frtree;

namespace
{
    constexpr std::uint64_t kSeed = 20240521;

    // A 15 x 8 m forest of 0.1-0.25 m trunks at 0.4 per m^2, with a clearing around the sensor.
    World forest(const Eigen::Vector2d &clearing)
    {
        World world(Box2(Eigen::Vector2d(-7.5, -4.0), Eigen::Vector2d(7.5, 4.0)));
        std::mt19937_64 rng(kSeed);
        std::uniform_real_distribution<double> x(-7.5, 7.5), y(-4.0, 4.0), r(0.1, 0.25);
        while (world.obstacles().size() < 48)
        {
            const Eigen::Vector2d c(x(rng), y(rng));
            if ((c - clearing).norm() > 0.8)
                world.addObstacle(CircleObstacle{c, r(rng)});
        }
        return world;
    }

    struct UpdateFixture
    {
        Footprint robot = Footprint::box(0.6, 0.4);
        DynamicTreeUpdate update{robot};
        Scan scan;
        Eigen::Vector2d goal{7.0, 0.0};
        std::vector<DirectedSequence> children;
        std::vector<Eigen::Vector2d> obstacles;
        std::vector<ConvexPolygon> history;

        UpdateFixture()
        {
            // The first sensor position along the forest's midline that sees 6-10 interesting directions.
            for (double px = -6.0; px < 6.0 && (children.size() < 6 || children.size() > 10); px += 0.25)
            {
                const Eigen::Vector2d p(px, 0.0);
                const World world = forest(p);
                scan = Lidar(world, LidarParams()).scan(Pose2(p, 0.0));
                FreeRegionTree probe(p);
                const ExpansionReport report = update.expand(probe, probe.root(), scan, goal);
                children.clear();
                for (NodeId id : report.children)
                    children.emplace_back(probe.node(id).direction, probe.node(id).sequence);
            }
            obstacles = visibleBoundaryPoints(scan, update.params().boundarySpacing);
            // Visited and dead regions around the sensor, as a long exploration leaves them.
            std::mt19937_64 rng(kSeed);
            std::uniform_real_distribution<double> x(-7.5, 7.5), y(-4.0, 4.0);
            for (int i = 0; i < 100; ++i)
            {
                const Eigen::Vector2d c(x(rng), y(rng));
                history.push_back(
                    ConvexPolygon::fromBox(Box2(c - Eigen::Vector2d(0.3, 0.3), c + Eigen::Vector2d(0.3, 0.3))));
            }
        }

        FreeRegionTree freshTree() const
        {
            FreeRegionTree tree(scan.pose.position());
            for (std::size_t i = 0; i < history.size(); ++i)
                if (i % 2 == 0)
                    tree.addVisitedRegion(history[i]);
                else
                    tree.markDead(tree.root(), history[i]);  // the root's status is irrelevant here
            return tree;
        }
    };

    const UpdateFixture &updateFixture()
    {
        static const UpdateFixture f;
        return f;
    }

    // A 500-node tree grown like an exploration: again and again a random open node is chosen (visited, its
    // region in V) and extended by 2-4 children along rays 1.5-3 m long with rectangular regions. The last node
    // extended is where the robot is. For backtracking, a copy where that node's children were all pruned and
    // the node is dead (its region in D).
    struct SelectionFixture
    {
        FreeRegionTree tree{Eigen::Vector2d::Zero()};
        FreeRegionTree trapped{Eigen::Vector2d::Zero()};
        IntermediateGoalSelection selection;
        NodeId current{0};
        Eigen::Vector2d goal{30.0, 5.0};

        static RegionSequence rayRegions(const Eigen::Vector2d &o, double angle, double length)
        {
            const auto rect = [&](double from, double to)
            {
                return ConvexPolygon::fromOrientedBox(o + 0.5 * (from + to) * unitVector(angle),
                                                      Eigen::Vector2d(to - from, 1.0), angle);
            };
            RegionSequence s;
            s.regions = {rect(0.05 * length, 0.45 * length), rect(0.40 * length, 0.70 * length),
                         rect(0.65 * length, 0.90 * length)};
            s.replanPoint = s.regions[1].centroid();
            return s;
        }

        void extend(NodeId n, std::mt19937_64 &rng)
        {
            std::uniform_real_distribution<double> turn(-1.2, 1.2), length(1.5, 3.0);
            const double heading = tree.node(n).isRoot() ? 0.0 : tree.node(n).direction.angle;
            for (int k = std::uniform_int_distribution<int>(2, 4)(rng); k > 0; --k)
            {
                InterestingDirection d;
                d.angle = wrapAngle(heading + turn(rng));
                d.freeLength = length(rng);
                tree.addChild(n, d, rayRegions(tree.node(n).replanPoint, d.angle, d.freeLength));
            }
            tree.markExpanded(n);
        }

        SelectionFixture()
        {
            std::mt19937_64 rng(kSeed);
            extend(tree.root(), rng);
            while (tree.size() < 500)
            {
                std::vector<NodeId> open;
                for (const TreeNode &n : tree.nodes())
                    if (n.status == NodeStatus::Open)
                        open.push_back(n.id);
                current = open[std::uniform_int_distribution<std::size_t>(0, open.size() - 1)(rng)];
                tree.markVisited(current, selection.visitedRegion(tree.node(current)));
                extend(current, rng);
            }
            trapped = tree;
            for (NodeId c : tree.node(current).children)
                trapped.markPruned(c, PruneReason::Area);
            const Eigen::Vector2d p = tree.node(current).replanPoint, half(1.0, 1.0);
            trapped.markDead(current, ConvexPolygon::fromBox(Box2(p - half, p + half)));
        }
    };

    const SelectionFixture &selectionFixture()
    {
        static const SelectionFixture f;
        return f;
    }

    // Times \e work on a fresh copy of \e prototype in every iteration, for work that changes the tree; the copy
    // is made, and the last one destroyed, outside the timed region.
    template <typename Work>
    void onFreshCopies(benchmark::State &state, const FreeRegionTree &prototype, Work work)
    {
        std::optional<FreeRegionTree> tree;
        for (auto _ : state)
        {
            state.PauseTiming();
            tree.emplace(prototype);
            state.ResumeTiming();
            work(*tree);
        }
    }

    void selectFrom(benchmark::State &state, const FreeRegionTree &prototype)
    {
        const SelectionFixture &f = selectionFixture();
        std::size_t candidates = 0;
        // Selection marks its choice visited.
        onFreshCopies(state, prototype,
                      [&](FreeRegionTree &tree)
                      {
                          const GoalSelectionResult r = f.selection.select(tree, f.current, f.goal);
                          benchmark::DoNotOptimize(r.node);
                          candidates = r.candidates.size();
                      });
        state.counters["nodes"] = static_cast<double>(prototype.size());
        state.counters["visited"] = static_cast<double>(prototype.visitedRegions().size());
        state.counters["candidates"] = static_cast<double>(candidates);
    }
}  // namespace

static void BM_TreeUpdatePruning(benchmark::State &state)
{
    const UpdateFixture &f = updateFixture();
    std::size_t kept = 0;
    onFreshCopies(state, f.freshTree(),
                  [&](FreeRegionTree &tree)
                  {
                      f.update.addChildren(tree, tree.root(), f.children);
                      const PruneReport report = f.update.prune(tree, tree.root(), 0.0, f.obstacles);
                      kept = report.kept().size();
                      benchmark::DoNotOptimize(kept);
                  });
    state.counters["children"] = static_cast<double>(f.children.size());
    state.counters["kept"] = static_cast<double>(kept);
    state.counters["history"] = static_cast<double>(f.history.size());
}
// The untimed copy of the tree in every iteration would make an adaptive iteration count run for minutes.
BENCHMARK(BM_TreeUpdatePruning)->Unit(benchmark::kMicrosecond)->Iterations(5000);

static void BM_TreeUpdateWholeAlgorithm1(benchmark::State &state)
{
    const UpdateFixture &f = updateFixture();
    for (auto _ : state)
    {
        FreeRegionTree tree(f.scan.pose.position());
        benchmark::DoNotOptimize(f.update.expand(tree, tree.root(), f.scan, f.goal).children.size());
    }
    state.counters["beams"] = static_cast<double>(f.scan.size());
}
BENCHMARK(BM_TreeUpdateWholeAlgorithm1)->Unit(benchmark::kMicrosecond);

static void BM_GoalSelection500FromExpandedNode(benchmark::State &state)
{
    selectFrom(state, selectionFixture().tree);
}
BENCHMARK(BM_GoalSelection500FromExpandedNode)->Unit(benchmark::kMicrosecond)->Iterations(2000);

static void BM_GoalSelection500Backtracking(benchmark::State &state)
{
    selectFrom(state, selectionFixture().trapped);
}
BENCHMARK(BM_GoalSelection500Backtracking)->Unit(benchmark::kMicrosecond)->Iterations(2000);

namespace
{
    // The planner's cost-to-go settings for the 0.6 x 0.4 m box: 0.05 m cells, inflation 0.1625 m, room 0.36 m,
    // tight cost 2, gaps under 0.406 m (its width and the margins) closed.
    CostToGoParams plannerFieldParams()
    {
        CostToGoParams params;
        params.resolution = 0.05;
        params.inflation = 0.1625;
        params.room = 0.36;
        params.tightCost = 2.0;
        params.closedGap = 0.406;
        return params;
    }

    const Box2 kFieldBounds(Eigen::Vector2d(-7.5, -2.5), Eigen::Vector2d(7.5, 2.5));
}  // namespace

// The global choice's per-cycle work on a 15 x 5 m world, with the planner's settings (the paper has no such step,
// FRTree's whole cycle must stay <= 20 ms): stamping one scan's hits (seen before, after the first iteration), the
// Dijkstra from the goal and the guide's way from the robot; adding a region to a graph of 400 seen regions and
// searching it from the robot.
static void BM_CostToGoFieldScanAndUpdate(benchmark::State &state)
{
    const UpdateFixture &f = updateFixture();
    const std::vector<Eigen::Vector2d> hits = f.scan.hitPoints();
    CostToGoField field(kFieldBounds, plannerFieldParams());
    for (auto _ : state)
    {
        field.addObstaclePoints(hits);
        field.update(f.goal);
        benchmark::DoNotOptimize(field.wayFrom(f.scan.pose.position(), 5.0));
    }
    state.counters["hits"] = static_cast<double>(hits.size());
}
BENCHMARK(BM_CostToGoFieldScanAndUpdate)->Unit(benchmark::kMicrosecond);

// A scan's hits stamped into a field that has seen none of them, with the gaps narrower than the box (0.406 m, its
// width and the margins) closed (1) or left open (0): the closing's cost for a scan of new points, the most it costs
// a cycle (points within 1 cm of kept ones are not new).
static void BM_CostToGoFieldFreshScan(benchmark::State &state)
{
    const UpdateFixture &f = updateFixture();
    const std::vector<Eigen::Vector2d> hits = f.scan.hitPoints();
    CostToGoParams params = plannerFieldParams();
    if (state.range(0) == 0)
        params.closedGap = 0.0;
    for (auto _ : state)
    {
        state.PauseTiming();
        CostToGoField field(kFieldBounds, params);
        state.ResumeTiming();
        field.addObstaclePoints(hits);
        benchmark::DoNotOptimize(field.blocked(f.goal));
    }
}
BENCHMARK(BM_CostToGoFieldFreshScan)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

static void BM_RegionGraphAddAndSearch400(benchmark::State &state)
{
    // 400 regions of the children's shapes, spread along the forest as a navigation leaves them.
    const UpdateFixture &f = updateFixture();
    const Footprint robot = Footprint::box(0.6, 0.4);
    RegionGraph graph(robot, 0.005);
    std::mt19937_64 rng(kSeed);
    std::uniform_real_distribution<double> dx(-6.0, 6.0), dy(-1.0, 1.0);
    for (int k = 0; graph.size() < 400; ++k)
    {
        const ConvexPolygon &q = f.children[k % f.children.size()].second.regions[k % 2];
        graph.add(q.transformed(Pose2(dx(rng), dy(rng), 0.0)), 0);
    }
    const ConvexPolygon fresh = f.children.front().second.regions[0];
    for (auto _ : state)
    {
        state.PauseTiming();
        RegionGraph g = graph;  // one more region each iteration, on the same 400 (the copy is not timed)
        state.ResumeTiming();
        g.add(fresh, 1);
        g.search(Pose2(f.scan.pose.position(), 0.0), -0.005);
        benchmark::DoNotOptimize(g.distanceTo(g.size() - 1, f.goal));
    }
    state.counters["edges"] = static_cast<double>(graph.edgeCount());
}
BENCHMARK(BM_RegionGraphAddAndSearch400)->Unit(benchmark::kMicrosecond)->Iterations(200);
