// Uses the installed library as a user would: geometry, and an OMPL header through the exported target.
#include <ompl/base/spaces/SE2StateSpace.h>

#include <iostream>

#include "ompl_frtree/geometry/ConvexPolygon.h"
#include "ompl_frtree/geometry/Footprint.h"

int main()
{
    const auto region = ompl_frtree::ConvexPolygon::fromBox({Eigen::Vector2d(0, 0), Eigen::Vector2d(2, 1)});
    const auto robot = ompl_frtree::Footprint::box(0.6, 0.4);
    auto space = std::make_shared<ompl::base::SE2StateSpace>();
    const bool inside = region.containsFootprint(robot, ompl_frtree::Pose2(1.0, 0.5, 0.0));
    std::cout << "area " << region.area() << " contains " << inside << " dims " << space->getDimension() << "\n";
    return inside && region.area() == 2.0 && space->getDimension() == 3 ? 0 : 1;
}
