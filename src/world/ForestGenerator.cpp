#include "ompl_frtree/world/ForestGenerator.h"

#include <random>

#include "GeneratorSupport.h"
#include "ompl_frtree/world/CollisionChecker.h"

namespace ompl_frtree
{
    namespace
    {
        using Eigen::Vector2d;
        // The checks and helpers both generators share.
        using namespace generator;

        // More obstacles than this is surely a mistake (the check below is quadratic in the count).
        constexpr long kMaxObstacles = 10000;

        void validate(const ForestParams &p)
        {
            requirePositive(p.length, "length:");
            requirePositive(p.width, "width:");
            requireNonNegative(p.density, "density:");
            require(p.density * p.length * p.width <= kMaxObstacles, "density:", "asks for too many obstacles",
                    p.density);
            require(p.circleFraction >= 0.0 && p.circleFraction <= 1.0, "circle_fraction:", "must be in [0, 1]",
                    p.circleFraction);
            require(positive(p.minRadius) && positive(p.maxRadius) && p.minRadius <= p.maxRadius,
                    "radius:", "needs 0 < min <= max", p.maxRadius);
            require(positive(p.minBoxSide) && positive(p.maxBoxSide) && p.minBoxSide <= p.maxBoxSide,
                    "box_side:", "needs 0 < min <= max", p.maxBoxSide);
            const double largest = std::max(p.maxRadius, p.maxBoxSide / std::sqrt(2.0));
            require(2.0 * largest < std::min(p.length, p.width), "radius:", "obstacles must fit inside the bounds",
                    largest);
            requireNonNegative(p.clearance, "clearance:");
            requireNonNegative(p.minGap, "gap:");
            require(positive(p.endMargin) && 2.0 * p.endMargin < p.length,
                    "end_margin:", "must be positive and below half the length", p.endMargin);
            requireNonNegative(p.lateralMargin, "lateral_margin:");
            require(p.maxAttempts >= 1, "max_attempts:", "must be >= 1", p.maxAttempts);
        }

        // A circle or box of random size centred at the origin (moved into place by the caller).
        Obstacle randomShape(std::mt19937_64 &rng, const ForestParams &p)
        {
            std::uniform_real_distribution<double> unit(0.0, 1.0);
            if (unit(rng) < p.circleFraction)
                return CircleObstacle{{0.0, 0.0},
                                      std::uniform_real_distribution<double>(p.minRadius, p.maxRadius)(rng)};
            std::uniform_real_distribution<double> side(p.minBoxSide, p.maxBoxSide);
            const double a = side(rng), b = side(rng);
            return BoxObstacle{{0.0, 0.0}, {a, b}, std::uniform_real_distribution<double>(0.0, M_PI)(rng)};
        }

        Obstacle placedAt(Obstacle o, const Vector2d &center)
        {
            if (auto *c = std::get_if<CircleObstacle>(&o))
                c->center = center;
            else
                std::get<BoxObstacle>(o).center = center;
            return o;
        }

        bool keepsApart(const BoundingCircle &candidate, const std::vector<BoundingCircle> &placed, double gap)
        {
            for (const auto &b : placed)
                if ((candidate.center - b.center).norm() < candidate.radius + b.radius + gap)
                    return false;
            return true;
        }
    }  // namespace

    Scenario generateForest(const ForestParams &p)
    {
        validate(p);
        std::mt19937_64 rng(p.seed);
        Scenario s = generator::emptyScenario(p, Box2(Vector2d(0.0, 0.0), Vector2d(p.length, p.width)));
        // Start and goal at the short ends, laterally anywhere but near the long sides.
        const double margin = std::min(p.lateralMargin, 0.5 * p.width);
        std::uniform_real_distribution<double> lateral(margin, p.width - margin);
        const Vector2d start(p.endMargin, lateral(rng)), goal(p.length - p.endMargin, lateral(rng));
        s.start = Pose2(start, std::atan2(goal.y() - start.y(), goal.x() - start.x()));
        s.goal = goal;
        if (CollisionChecker(s.world, s.robot.footprint).inCollision(s.start))
            require(false, "end_margin:", "leaves no room for the robot at the start", p.endMargin);

        const long count = std::lround(p.density * p.length * p.width);
        std::vector<BoundingCircle> placed;
        for (long i = 0; i < count; ++i)
        {
            const Obstacle shape = randomShape(rng, p);
            const double r = boundingCircle(shape).radius;
            std::uniform_real_distribution<double> ux(r, p.length - r), uy(r, p.width - r);
            bool done = false;
            for (int attempt = 0; attempt < p.maxAttempts && !done; ++attempt)
            {
                const BoundingCircle candidate{{ux(rng), uy(rng)}, r};
                done = (candidate.center - start).norm() - r >= p.clearance &&
                       (candidate.center - goal).norm() - r >= p.clearance && keepsApart(candidate, placed, p.minGap);
                if (done)
                {
                    placed.push_back(candidate);
                    s.world.addObstacle(placedAt(shape, candidate.center));
                }
            }
            require(done, "density:", "is too high to place every obstacle with the gaps and clearances asked",
                    p.density);
        }
        return s;
    }
}  // namespace ompl_frtree
