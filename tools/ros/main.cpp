// undertow-ros: Undertow's currents and wave loads in a ROS 1 world (UUV
// Simulator, DAVE). Per vehicle it reads /<name>/pose_gt and publishes the
// current at the vehicle and the wave wrench on it; it also publishes the
// current at the world origin on /hydrodynamics/current_velocity, the topic
// UUV Simulator's ocean world plugin publishes, so that a world can swap its
// uniform current for Undertow's.
#include <csignal>
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include <geometry_msgs/TwistStamped.h>
#include <ros/ros.h>
#include <tf2_ros/transform_listener.h>

#include "model_file/model_file.hpp"
#include "undertow/loader.h"
#include "vehicle_bridge.hpp"
#include "world_frame.hpp"

namespace {

const char *kUsage =
    R"(usage: undertow-ros --model MODEL.json [--model MODEL.json] [--vehicle NAME]...
       undertow-ros --plugin NAME [--config JSON] [--vehicle NAME]...

A ROS 1 node. Each --model is a model file ({"plugin": NAME, "config": {...}}
or "config_file", as undertow diagnose writes and undertow eval reads); give one
currents model, one waves model, or one of each. Vehicles come from --vehicle
(repeated) or the private parameter ~vehicles (a list of names).

Per vehicle NAME:
  subscribes /NAME/POSE_TOPIC          nav_msgs/Odometry (ground truth, ENU)
  publishes  /NAME/undertow/current_velocity  geometry_msgs/TwistStamped,
             the current at the vehicle, world ENU, m/s (linear part)
  publishes  /NAME/undertow/wave_wrench       geometry_msgs/WrenchStamped,
             body FLU, N and N m about the body origin (waves model)
and /hydrodynamics/current_velocity at ~origin, at ~origin_rate_hz.

Model time: t = (ROS seconds - epoch) + nanoseconds * 1e-9, where epoch is the
model configuration's "epoch" (ISO 8601 UTC), else 0. With use_sim_time ROS
time is /clock.

Private parameters (defaults): ~vehicles [], ~pose_topic "pose_gt",
~world_frame "world", ~ned_frame "world_ned", ~twist_frame "world" (or
"child": the odometry's twist in its child frame, as nav_msgs documents;
UUV Simulator's pose_gt gives world-frame rates), ~use_tf false (look other
frames up with tf2), ~origin [0, 0, 0], ~origin_rate_hz 10 (0: off), ~waves_model "" (a second
model file, as another --model).

Exit status: 0 after a clean shutdown, 1 a model could not be loaded,
2 bad usage.
)";

struct Args {
    std::vector<std::string> models;
    std::string plugin, config = "{}";
    std::vector<std::string> vehicles;
};

int parse(int argc, char **argv, Args &a) {
    for (int i = 1; i < argc; ++i) {
        const std::string s = argv[i];
        auto value = [&](std::string &out) {
            if (i + 1 >= argc) return false;
            out = argv[++i];
            return true;
        };
        std::string v;
        if (s == "-h" || s == "--help") {
            std::cout << kUsage;
            return 0;
        } else if (s == "--model" && value(v)) {
            a.models.push_back(v);
        } else if (s == "--plugin" && value(v)) {
            a.plugin = v;
        } else if (s == "--config" && value(v)) {
            a.config = v;
        } else if (s == "--vehicle" && value(v)) {
            a.vehicles.push_back(v);
        } else {
            std::cerr << "undertow-ros: unexpected argument '" << s << "' (--help)\n";
            return 2;
        }
    }
    if (a.models.empty() == a.plugin.empty()) {
        std::cerr << "undertow-ros: give --model FILE (once or twice) or --plugin NAME\n";
        return 2;
    }
    return -1;
}

void log_to_ros(void *, env_status level, const char *message) {
    if (level >= ENV_ERROR)
        ROS_ERROR("undertow: %s", message);
    else if (level >= ENV_WARNING)
        ROS_WARN("undertow: %s", message);
    else
        ROS_INFO("undertow: %s", message);
}

struct Loaded {
    undertow_env *env = nullptr;
    uint32_t capabilities = 0;
    undertow::ros_bridge::ModelClock clock;
    std::string name;
};

// One model: its plugin, configuration and epoch.
bool load(const std::string &plugin, const nlohmann::json &config, const std::string &name,
          Loaded &out) {
    env_host_callbacks host{sizeof(env_host_callbacks), 0, nullptr, &log_to_ros};
    if (undertow_env_open(plugin.c_str(), config.dump().c_str(), &host, &out.env) >= ENV_ERROR) {
        std::cerr << "undertow-ros: " << name << ": " << undertow_last_error(out.env) << "\n";
        undertow_env_destroy(out.env);
        out.env = nullptr;
        return false;
    }
    out.capabilities = undertow_plugin_get_info(undertow_env_plugin(out.env))->capabilities;
    out.name = name;
    try {
        out.clock.epoch_unix_s = undertow::tools::model_epoch(config, name);
    } catch (const std::exception &e) {
        std::cerr << "undertow-ros: " << e.what() << "\n";
        return false;
    }
    return true;
}

} // namespace

int main(int argc, char **argv) {
    // ROS's own arguments (__name:=, remappings) go first, so --help works
    // without a master too.
    ros::init(argc, argv, "undertow_ros", ros::init_options::NoSigintHandler);
    Args a;
    if (const int s = parse(argc, argv, a); s >= 0) return s;

    ros::NodeHandle nh, pnh("~");
    // A second model from the private parameter, so that a launch file can
    // leave it out: ~waves_model (a model file path, empty for none).
    std::string waves_model;
    pnh.param<std::string>("waves_model", waves_model, "");
    if (!waves_model.empty()) a.models.push_back(waves_model);
    std::vector<Loaded> loaded;
    try {
        if (!a.plugin.empty()) {
            Loaded m;
            const nlohmann::json cfg = nlohmann::json::parse(a.config);
            if (!load(a.plugin, cfg, a.plugin, m)) return 1;
            loaded.push_back(m);
        }
        for (const std::string &f : a.models) {
            const nlohmann::json model = undertow::tools::read_model_file(f);
            Loaded m;
            if (!load(model["plugin"].get<std::string>(),
                      model.value("config", nlohmann::json::object()), f, m))
                return 1;
            loaded.push_back(m);
        }
    } catch (const std::exception &e) {
        std::cerr << "undertow-ros: " << e.what() << "\n";
        return 1;
    }
    undertow::ros_bridge::Models models;
    for (const Loaded &m : loaded) {
        auto &slot = (m.capabilities & ENV_CAP_WAVES) && !(m.capabilities & ENV_CAP_CURRENTS)
                         ? models.waves
                         : models.currents;
        if (slot.env) {
            std::cerr << "undertow-ros: two " << (&slot == &models.waves ? "waves" : "currents")
                      << " models (" << m.name << "); give at most one of each\n";
            return 2;
        }
        slot.env = m.env;
        slot.clock = m.clock;
    }

    // SIGINT after the models are loaded: ROS's handler, so shutdown is clean.
    std::signal(SIGINT, [](int) { ros::requestShutdown(); });
    std::vector<std::string> vehicles = a.vehicles;
    if (vehicles.empty()) pnh.getParam("vehicles", vehicles);
    undertow::ros_bridge::FrameNames names;
    pnh.param<std::string>("world_frame", names.world, names.world);
    pnh.param<std::string>("ned_frame", names.world_ned, names.world_ned);
    std::string twist_frame = "world", pose_topic = "pose_gt";
    pnh.param<std::string>("twist_frame", twist_frame, twist_frame);
    pnh.param<std::string>("pose_topic", pose_topic, pose_topic);
    if (twist_frame != "world" && twist_frame != "child") {
        ROS_FATAL("undertow-ros: ~twist_frame is 'world' or 'child', not '%s'",
                  twist_frame.c_str());
        return 2;
    }
    names.twist_in_world = twist_frame == "world";
    bool use_tf = false;
    pnh.param("use_tf", use_tf, false);
    std::shared_ptr<tf2_ros::Buffer> tf;
    std::unique_ptr<tf2_ros::TransformListener> listener;
    if (use_tf) {
        tf = std::make_shared<tf2_ros::Buffer>();
        listener = std::make_unique<tf2_ros::TransformListener>(*tf);
    }
    const undertow::ros_bridge::WorldFrame frames(names, tf);

    std::vector<std::unique_ptr<undertow::ros_bridge::VehicleBridge>> bridges;
    for (const std::string &v : vehicles)
        bridges.push_back(std::make_unique<undertow::ros_bridge::VehicleBridge>(nh, v, pose_topic,
                                                                                models, frames));

    // The world's current at one point, as UUV Simulator's ocean plugin gives it.
    ros::Publisher origin_pub;
    ros::Timer origin_timer;
    std::vector<double> origin{0, 0, 0};
    double rate = 10;
    pnh.param("origin_rate_hz", rate, rate);
    pnh.param("origin", origin, origin);
    if (origin.size() != 3) {
        ROS_FATAL("undertow-ros: ~origin is a list of three numbers (world ENU, m)");
        return 2;
    }
    if (models.currents.env && rate > 0) {
        origin_pub =
            nh.advertise<geometry_msgs::TwistStamped>("/hydrodynamics/current_velocity", 10);
        origin_timer = nh.createTimer(ros::Duration(1.0 / rate), [&](const ros::TimerEvent &) {
            const ros::Time now = ros::Time::now();
            double uvw[3];
            if (undertow_env_current_eval(models.currents.env, models.currents.clock.t(now), 1,
                                          origin.data(), uvw) >= ENV_DISCARD) {
                ROS_WARN_THROTTLE(5.0, "undertow-ros: no current at the origin: %s",
                                  undertow_last_error(models.currents.env));
                return;
            }
            geometry_msgs::TwistStamped out;
            out.header.stamp = now;
            out.header.frame_id = names.world;
            out.twist.linear.x = uvw[0];
            out.twist.linear.y = uvw[1];
            out.twist.linear.z = uvw[2];
            origin_pub.publish(out);
        });
    }
    ROS_INFO("undertow-ros: %zu vehicle(s); currents %s, waves %s", vehicles.size(),
             models.currents.env ? "on" : "off", models.waves.env ? "on" : "off");
    ros::spin();
    bridges.clear();
    for (Loaded &m : loaded) undertow_env_destroy(m.env);
    return 0;
}
