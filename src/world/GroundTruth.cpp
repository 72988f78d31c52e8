#include "ompl_frtree/world/GroundTruth.h"

#include <algorithm>
#include <cmath>

namespace ompl_frtree
{
    double pathLength(const std::vector<Pose2> &path)
    {
        double length = 0.0;
        for (std::size_t i = 1; i < path.size(); ++i)
            length += (path[i].position() - path[i - 1].position()).norm();
        return length;
    }

    PathCheck checkPath(const CollisionChecker &checker, const std::vector<Pose2> &path, double resolution)
    {
        PathCheck result;
        result.length = pathLength(path);
        for (std::size_t i = 0; i < path.size(); ++i)
        {
            if (i > 0)
            {
                result.maxStep = std::max(result.maxStep, (path[i].position() - path[i - 1].position()).norm());
                result.maxYawStep =
                    std::max(result.maxYawStep, std::abs(angleDifference(path[i].yaw, path[i - 1].yaw)));
            }
            const bool ok =
                i == 0 ? !checker.inCollision(path[i]) : checker.motionValid(path[i - 1], path[i], resolution);
            if (!ok && result.collisionFree)
            {
                result.collisionFree = false;
                result.firstCollision = i;
            }
        }
        return result;
    }

    double barnScore(bool reached, double travelTime, double referenceLength, double maxSpeed)
    {
        const double optimal = referenceLength / maxSpeed;
        return reached ? optimal / std::clamp(travelTime, 2.0 * optimal, 8.0 * optimal) : 0.0;
    }
}  // namespace ompl_frtree
