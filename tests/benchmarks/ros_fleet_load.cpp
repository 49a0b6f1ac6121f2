// The load of a ROS world on undertow-ros: N vehicles' odometry at R Hz for S
// seconds, each answered current counted, so that run_ros_fleet_bench.sh can
// hold the node's CPU time against the messages it served.
// Usage: ros_fleet_load N RATE_HZ SECONDS
#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include <geometry_msgs/TwistStamped.h>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>

int main(int argc, char **argv) {
    ros::init(argc, argv, "ros_fleet_load", ros::init_options::AnonymousName);
    if (argc != 4) {
        std::fprintf(stderr, "usage: ros_fleet_load N RATE_HZ SECONDS\n");
        return 2;
    }
    const int n = std::atoi(argv[1]);
    const double rate = std::atof(argv[2]), seconds = std::atof(argv[3]);
    ros::NodeHandle nh;
    std::vector<ros::Publisher> pubs;
    std::vector<ros::Subscriber> subs;
    std::atomic<long> answered{0};
    for (int i = 0; i < n; ++i) {
        const std::string name = "/auv" + std::to_string(i);
        pubs.push_back(nh.advertise<nav_msgs::Odometry>(name + "/pose_gt", 10));
        subs.push_back(nh.subscribe<geometry_msgs::TwistStamped>(
            name + "/undertow/current_velocity", 10,
            [&](const geometry_msgs::TwistStamped::ConstPtr &) { ++answered; }, ros::VoidConstPtr(),
            ros::TransportHints().tcpNoDelay()));
    }
    ros::AsyncSpinner spinner(1);
    spinner.start();
    // Wait until the node has subscribed to every vehicle and published back.
    for (int k = 0; k < 200; ++k) {
        bool all = true;
        for (int i = 0; i < n; ++i)
            all = all && pubs[i].getNumSubscribers() > 0 && subs[i].getNumPublishers() > 0;
        if (all) break;
        ros::Duration(0.05).sleep();
    }
    ros::WallRate r(rate);
    const long steps = static_cast<long>(seconds * rate);
    nav_msgs::Odometry m;
    m.header.frame_id = "world";
    m.pose.pose.orientation.w = 1;
    for (long s = 0; s < steps && ros::ok(); ++s) {
        m.header.stamp = ros::Time::now();
        for (int i = 0; i < n; ++i) {
            m.pose.pose.position.x = 10.0 * i + 0.1 * static_cast<double>(s);
            m.pose.pose.position.y = -5.0 * i;
            m.pose.pose.position.z = -2.0 - 0.1 * i;
            pubs[static_cast<size_t>(i)].publish(m);
        }
        r.sleep();
    }
    ros::WallDuration(0.5).sleep();
    std::printf("%ld %ld\n", steps * n, answered.load());
    return 0;
}
