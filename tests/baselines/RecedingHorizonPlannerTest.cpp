// RecedingHorizonPlanner: the sensor-only baseline reaches goals, never drives into what it has seen, and
// honours the termination condition. Outcomes are checked against the true world with the exact footprint.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <thread>

#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTXstatic.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/util/RandomNumbers.h>

#include "ompl_frtree/baselines/FootprintMotionValidator.h"
#include "ompl_frtree/baselines/PositionGoal.h"
#include "ompl_frtree/baselines/RecedingHorizonPlanner.h"
#include "ompl_frtree/baselines/WorldValidityChecker.h"
#include "ompl_frtree/adapter/StatePose.h"
#include "ompl_frtree/world/LidarSensor.h"
#include "ompl_frtree/world/GroundTruth.h"

#include "../support/YawCases.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;
using namespace ompl_frtree;

namespace
{
    const Footprint kBox = Footprint::box(0.6, 0.4);

    // A 12 m x 4 m field with trees between start (1, 2) and goal (11, 2), and a 3 m lidar.
    World forestStrip()
    {
        World w(Box2(Eigen::Vector2d(0, 0), Eigen::Vector2d(12, 4)));
        for (const auto &c : {Eigen::Vector2d(3.0, 2.0), Eigen::Vector2d(4.5, 1.0), Eigen::Vector2d(5.5, 2.6),
                              Eigen::Vector2d(7.0, 1.8), Eigen::Vector2d(8.5, 3.0), Eigen::Vector2d(9.0, 1.0)})
            w.addObstacle(CircleObstacle{c, 0.25});
        return w;
    }

    // The goal (11, 2) enclosed by a box of walls 0.1 m thick: unreachable.
    World enclosedGoal()
    {
        World w(Box2(Eigen::Vector2d(0, 0), Eigen::Vector2d(12, 4)));
        w.addObstacle(BoxObstacle{{11.0, 1.0}, {1.6, 0.1}, 0.0});
        w.addObstacle(BoxObstacle{{11.0, 3.0}, {1.6, 0.1}, 0.0});
        w.addObstacle(BoxObstacle{{10.2, 2.0}, {0.1, 2.1}, 0.0});
        w.addObstacle(BoxObstacle{{11.8, 2.0}, {0.1, 2.1}, 0.0});
        return w;
    }

    // The inner planner's budget in the tests: evaluations of its termination condition (one per iteration of
    // RRT*, RRTConnect and RRTX), not seconds, so what the tests assert does not move with the machine's load.
    constexpr unsigned int kInnerIterations = 500;

    struct Problem
    {
        Problem(const World &w, const ob::PlannerAllocator &inner, unsigned int innerIterations = kInnerIterations)
        {
            static const bool seeded = (ompl::RNG::setSeed(7), true);  // once per process: OMPL allows no reseed
            (void)seeded;
            world = std::make_shared<const World>(w);
            si = std::make_shared<ob::SpaceInformation>(makeSE2StateSpace(world->bounds()));
            truth = std::make_shared<WorldValidityChecker>(si, world, kBox);
            si->setStateValidityChecker(truth);
            si->setMotionValidator(std::make_shared<FootprintMotionValidator>(si, kBox));
            si->setup();
            pdef = std::make_shared<ob::ProblemDefinition>(si);
            ob::State *start = si->allocState();
            poseToState({1.0, 2.0, 0.0}, start);
            pdef->addStartState(start);
            si->freeState(start);
            pdef->setGoal(std::make_shared<PositionGoal>(si, Eigen::Vector2d(11.0, 2.0), 0.3));
            planner = std::make_shared<RecedingHorizonPlanner>(si, inner);
            planner->setSensor(std::make_shared<LidarSensor>(world, LidarParams{3.0, 360.0, 360, 0.0}));
            planner->setFootprint(kBox);
            planner->setInnerIterations(innerIterations);
            planner->setProblemDefinition(pdef);
            planner->setup();
        }

        std::shared_ptr<const World> world;
        ob::SpaceInformationPtr si;
        std::shared_ptr<WorldValidityChecker> truth;
        ob::ProblemDefinitionPtr pdef;
        std::shared_ptr<RecedingHorizonPlanner> planner;
    };

    ob::PlannerAllocator rrtstar()
    {
        return [](const ob::SpaceInformationPtr &si) { return std::make_shared<og::RRTstar>(si); };
    }
}  // namespace

TEST(RecedingHorizonPlanner, ReachesTheGoalThroughTreesCollisionFree)
{
    Problem p(forestStrip(), rrtstar());
    const ob::PlannerStatus status = p.planner->solve(ob::timedPlannerTerminationCondition(60.0));
    EXPECT_EQ(status, ob::PlannerStatus::EXACT_SOLUTION);
    const auto &path = p.planner->getExecutedPath();
    ASSERT_GE(path.size(), 2u);
    EXPECT_LE((path.back().position() - Eigen::Vector2d(11.0, 2.0)).norm(), 0.3);
    const PathCheck check = checkPath(p.truth->checker(), path);
    EXPECT_TRUE(check.collisionFree) << "first collision at pose " << check.firstCollision;
    EXPECT_LE(check.maxStep, 0.01 + 1e-9);
    EXPECT_LE(check.maxYawStep, 0.0174533 + 1e-9);
    EXPECT_GE(check.length, 10.0 - 0.3);
    RecordProperty("driven_poses", static_cast<int>(path.size()));  // the same on every run: no clock decides
    // More than one scan-plan-drive cycle: the 3 m sensor cannot see the goal from the start.
    EXPECT_GT(p.planner->getStats().cycles, 1);
    EXPECT_TRUE(p.planner->getStats().reached);
    // The solution in the problem definition is the driven trajectory.
    const auto solution = std::static_pointer_cast<og::PathGeometric>(p.pdef->getSolutionPath());
    EXPECT_EQ(solution->getStateCount(), path.size());
    EXPECT_FALSE(p.pdef->hasApproximateSolution());
}

TEST(RecedingHorizonPlanner, NeverDrivesIntoWhatItHasSeen)
{
    Problem p(enclosedGoal(), rrtstar());
    const ob::PlannerStatus status = p.planner->solve(ob::timedPlannerTerminationCondition(60.0));
    // The goal is walled in: the planner gives up after maxFailures cycles without progress.
    EXPECT_EQ(status, ob::PlannerStatus::APPROXIMATE_SOLUTION);
    EXPECT_FALSE(p.planner->getStats().reached);
    EXPECT_GE(p.planner->getStats().failures, static_cast<int>(p.planner->getMaxFailures()));
    const auto &path = p.planner->getExecutedPath();
    for (std::size_t i = 0; i < path.size(); ++i)
        ASSERT_FALSE(p.planner->getSeenObstacles().footprintHits(kBox, path[i], 0.0)) << "pose " << i;
    EXPECT_TRUE(checkPath(p.truth->checker(), path).collisionFree);
    EXPECT_GT(p.planner->getSeenObstacles().size(), 0u);
}

TEST(RecedingHorizonPlanner, HonoursTheTerminationCondition)
{
    Problem p(forestStrip(), rrtstar());
    // Already fired: no cycle at all, the path is the start.
    EXPECT_EQ(p.planner->solve(ob::PlannerTerminationCondition([] { return true; })),
              ob::PlannerStatus::APPROXIMATE_SOLUTION);
    EXPECT_EQ(p.planner->getStats().cycles, 0);
    EXPECT_EQ(p.planner->getExecutedPath().size(), 1u);

    // Fires once the first inner query has returned: exactly one cycle.
    p.planner->clear();
    p.pdef->clearSolutionPaths();
    const RecedingHorizonPlanner &rh = *p.planner;
    p.planner->solve(ob::PlannerTerminationCondition([&rh] { return rh.getStats().replans >= 1; }));
    EXPECT_EQ(p.planner->getStats().cycles, 1);
    EXPECT_EQ(p.planner->getStats().replans, 1);
    EXPECT_FALSE(p.planner->getStats().reached);
}

TEST(RecedingHorizonPlanner, AcceptsAnyStartAndGoalHeading)
{
    // Start and goal states set with a raw yaw of +-pi or beyond OMPL's [-pi, pi) (used to be "no valid start",
    // or an abort in SO2StateSpace::distance when the goal's distance was measured). Two cycles each (stopped by
    // a replan count, not a clock): the driven path starts at the wrapped heading and stays inside the range.
    for (double yaw : ompl_frtree::testing::awkwardYaws())
    {
        Problem p(forestStrip(),
                  [](const ob::SpaceInformationPtr &si) { return std::make_shared<og::RRTConnect>(si); });
        ob::ScopedState<ob::SE2StateSpace> start(p.si), goal(p.si);
        start->setXY(1.0, 2.0);
        start->setYaw(yaw);
        goal->setXY(11.0, 2.0);
        goal->setYaw(yaw);
        p.pdef->clearStartStates();
        p.pdef->addStartState(start);
        p.pdef->setGoalState(goal, 0.3);
        p.planner->clear();
        const RecedingHorizonPlanner &rh = *p.planner;
        const ob::PlannerStatus status =
            p.planner->solve(ob::PlannerTerminationCondition([&rh] { return rh.getStats().replans >= 2; }));
        EXPECT_EQ(status, ob::PlannerStatus::APPROXIMATE_SOLUTION) << yaw;
        const auto &path = p.planner->getExecutedPath();
        ASSERT_GE(path.size(), 2u) << yaw;
        EXPECT_EQ(path.front().yaw, wrapAngle(yaw)) << yaw;
        EXPECT_TRUE(std::all_of(path.begin(), path.end(),
                                [](const Pose2 &q) { return ompl_frtree::testing::inSo2Range(q.yaw); }))
            << yaw;
        EXPECT_GT(p.pdef->getSolutionPath()->length(), 0.5) << yaw;  // SO2StateSpace::distance asserts on each state
        EXPECT_TRUE(checkPath(p.truth->checker(), path).collisionFree) << yaw;
    }
}

namespace
{
    // An inner planner that never finds a path and records how many times it evaluated its termination condition
    // before that fired: the budget it was given.
    class CountingPlanner : public ob::Planner
    {
    public:
        CountingPlanner(const ob::SpaceInformationPtr &si, std::vector<long> *budgets)
            : ob::Planner(si, "Counting"), budgets_(budgets)
        {
        }
        ob::PlannerStatus solve(const ob::PlannerTerminationCondition &ptc) override
        {
            long evaluations = 0;  // those that let it go on
            while (!ptc)
            {
                ++evaluations;
                std::this_thread::sleep_for(std::chrono::milliseconds(1));  // slower than the inner time allows
            }
            budgets_->push_back(evaluations);
            return ob::PlannerStatus::TIMEOUT;
        }

    private:
        std::vector<long> *budgets_;
    };
}  // namespace

TEST(RecedingHorizonPlanner, InnerIterationsAreADeterministicBudget)
{
    // With inner_iterations set, each inner query gets exactly that many evaluations of its termination condition
    // that let it go on (the next one stops it), doubled after each failed cycle up to maxInnerTimeFactor (8) times,
    // whatever the clock says: the inner time is not used at all. The counting planner takes at least 1 ms per
    // evaluation, so 60 evaluations outlast the 50 ms inner time (and so on for each doubling): a time budget would cut
    // them short. About 1.4 s of sleeping, no CPU to speak of.
    std::vector<long> budgets;
    Problem p(forestStrip(), [&budgets](const ob::SpaceInformationPtr &si)
              { return std::make_shared<CountingPlanner>(si, &budgets); });
    p.planner->setInnerTime(0.05);
    EXPECT_TRUE(p.planner->params().setParam("inner_iterations", "60"));
    EXPECT_EQ(p.planner->getInnerIterations(), 60u);
    EXPECT_EQ(p.planner->solve(ob::timedPlannerTerminationCondition(600.0)), ob::PlannerStatus::APPROXIMATE_SOLUTION);
    EXPECT_EQ(budgets, (std::vector<long>{60, 120, 240, 480, 480}));  // maxFailures 5 cycles without progress
    EXPECT_EQ(p.planner->getStats().replans, 5);
    EXPECT_EQ(p.planner->getStats().failures, 5);
}

TEST(RecedingHorizonPlanner, NameAndParametersComeFromTheInnerPlanner)
{
    Problem p(forestStrip(), [](const ob::SpaceInformationPtr &si) { return std::make_shared<og::RRTXstatic>(si); });
    EXPECT_EQ(p.planner->getName(), "RecedingHorizonRRTXstatic");
    auto &params = p.planner->params();
    EXPECT_TRUE(params.setParam("inner_time", "0.3"));
    EXPECT_DOUBLE_EQ(p.planner->getInnerTime(), 0.3);
    EXPECT_TRUE(params.setParam("inner.range", "0.75"));
    EXPECT_DOUBLE_EQ(std::static_pointer_cast<og::RRTXstatic>(p.planner->getInnerPlanner())->getRange(), 0.75);
    EXPECT_TRUE(params.hasParam("inner_iterations"));
    EXPECT_TRUE(params.setParam("inner_iterations", "0"));
    EXPECT_EQ(p.planner->getInnerIterations(), 0u);
    EXPECT_TRUE(params.hasParam("horizon"));
    EXPECT_TRUE(params.hasParam("margin"));
    EXPECT_THROW(p.planner->setInnerTime(0.0), std::invalid_argument);
    EXPECT_THROW(p.planner->setMaxFailures(0), std::invalid_argument);
    EXPECT_THROW(RecedingHorizonPlanner(p.si, ob::PlannerAllocator()), std::invalid_argument);
}

TEST(RecedingHorizonPlanner, GoalAtTheStartIsSolvedWithoutPlanning)
{
    Problem p(forestStrip(), [](const ob::SpaceInformationPtr &si) { return std::make_shared<og::RRTConnect>(si); });
    p.pdef->setGoal(std::make_shared<PositionGoal>(p.si, Eigen::Vector2d(1.1, 2.0), 0.3));
    p.planner->clear();
    EXPECT_EQ(p.planner->solve(ob::timedPlannerTerminationCondition(5.0)), ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_EQ(p.planner->getStats().cycles, 0);
}
