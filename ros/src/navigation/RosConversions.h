#ifndef OMPL_FRTREE_ROS_ROS_CONVERSIONS_
#define OMPL_FRTREE_ROS_ROS_CONVERSIONS_

#include <geometry_msgs/Pose.h>
#include <geometry_msgs/PoseStamped.h>
#include <geometry_msgs/Transform.h>
#include <sensor_msgs/LaserScan.h>

#include <string>

#include "ompl_frtree/geometry/Pose2.h"
#include "ompl_frtree/geometry/Scan.h"

namespace ompl_frtree_ros
{
    /** \brief The heading (rotation about z) of \e q. */
    double yawOf(const geometry_msgs::Quaternion &q);
    /** \brief The planar pose of \e pose. */
    ompl_frtree::Pose2 poseOf(const geometry_msgs::Pose &pose);
    /** \brief The planar pose of \e transform. */
    ompl_frtree::Pose2 poseOf(const geometry_msgs::Transform &transform);
    /** \brief \e pose in \e frame at \e stamp. */
    geometry_msgs::PoseStamped stamped(const ompl_frtree::Pose2 &pose, const std::string &frame,
                                       const ros::Time &stamp);
    /** \brief The LaserScan's beams in increasing angle in [-pi, pi) (any angle range, either direction), the pose
        left to the caller. A beam that is not a valid return (NaN, +inf, beyond range_max) has none; one nearer than
        range_min is a return at range_min. */
    ompl_frtree::Scan toScan(const sensor_msgs::LaserScan &scan);
}  // namespace ompl_frtree_ros

#endif
