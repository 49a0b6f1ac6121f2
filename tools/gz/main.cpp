// undertow-gz: Undertow's currents on Gazebo transport, for Gazebo Sim's
// Hydrodynamics system: the current at one point on /ocean_current, and per
// vehicle on /model/<name>/ocean_current from the vehicle's pose. Each message
// carries in its header the time it was evaluated at.
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <iostream>
#include <mutex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <ignition/msgs/clock.pb.h>
#include <ignition/msgs/pose.pb.h>
#include <ignition/msgs/vector3d.pb.h>
#include <ignition/transport/Node.hh>

#include "model_file/model_file.hpp"
#include "model_file/model_time.hpp"
#include "undertow/loader.h"

namespace {

const char *kUsage =
    R"(usage: undertow-gz --model MODEL.json [--at X,Y,Z] [--rate HZ] [--vehicle NAME]...
                   [--pose-topic PATTERN] [--clock-topic TOPIC]

Publishes on Gazebo transport (ignition-transport 11):
  /ocean_current                ignition.msgs.Vector3d, world ENU, m/s: the
                                current at --at (default 0,0,0), at --rate HZ
                                (default 10), what Gazebo Sim's Hydrodynamics
                                system reads when its <namespace> is not set
  /model/NAME/ocean_current     per --vehicle NAME, at the vehicle's position,
                                each time its pose arrives on PATTERN with
                                {name} replaced (default /model/{name}/pose,
                                ignition.msgs.Pose, what the PosePublisher
                                system publishes); the topic Hydrodynamics reads
                                with <namespace>NAME</namespace>
Each message's header stamp is the time the current was evaluated at: the
simulation's, from --clock-topic (ignition.msgs.Clock, e.g. /clock or
/world/WORLD/clock), else the pose's stamp, else the system clock. Model time
t = (seconds - epoch) + nanoseconds * 1e-9, epoch the configuration's "epoch".
MODEL.json is a model file ({"plugin": NAME, "config": {...}}).
Exit status: 0 after SIGINT or SIGTERM, 1 the model could not be loaded or a
topic advertised, 2 bad usage.
)";

std::atomic<bool> g_stop{false};

struct Stamp {
    int64_t sec = 0;
    int32_t nsec = 0;
};

class Publisher {
  public:
    Publisher(undertow_env *env, double epoch) : env_(env), epoch_(epoch) {}

    // The current at xyz at the stamp, in the message; false (and said once
    // per reason) when the model has no value there.
    bool fill(const Stamp &s, const double xyz[3], ignition::msgs::Vector3d &out) {
        const double t = undertow::tools::model_time(s.sec, s.nsec, epoch_);
        double uvw[3];
        std::lock_guard<std::mutex> lock(mutex_);
        if (undertow_env_current_eval(env_, t, 1, xyz, uvw) >= ENV_DISCARD) {
            const std::string why = undertow_last_error(env_);
            if (why != said_) std::cerr << "undertow-gz: " << why << "\n";
            said_ = why;
            return false;
        }
        out.mutable_header()->mutable_stamp()->set_sec(s.sec);
        out.mutable_header()->mutable_stamp()->set_nsec(s.nsec);
        out.set_x(uvw[0]);
        out.set_y(uvw[1]);
        out.set_z(uvw[2]);
        return true;
    }

  private:
    undertow_env *env_;
    double epoch_;
    std::mutex mutex_; // transport callbacks come on its threads
    std::string said_;
};

bool parse_point(const std::string &s, double xyz[3]) {
    std::istringstream in(s);
    char c1 = 0, c2 = 0;
    return static_cast<bool>(in >> xyz[0] >> c1 >> xyz[1] >> c2 >> xyz[2]) && c1 == ',' &&
           c2 == ',' && in.peek() == EOF;
}

Stamp system_now() {
    const auto ns = std::chrono::duration_cast<std::chrono::nanoseconds>(
                        std::chrono::system_clock::now().time_since_epoch())
                        .count();
    return {ns / 1000000000, static_cast<int32_t>(ns % 1000000000)};
}

} // namespace

int main(int argc, char **argv) {
    std::string model_path, pose_pattern = "/model/{name}/pose", clock_topic;
    std::vector<std::string> vehicles;
    double at[3] = {0, 0, 0}, rate = 10;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        const bool has = i + 1 < argc;
        if (a == "-h" || a == "--help") {
            std::cout << kUsage;
            return 0;
        } else if (a == "--model" && has) {
            model_path = argv[++i];
        } else if (a == "--at" && has) {
            if (!parse_point(argv[++i], at)) {
                std::cerr << "undertow-gz: --at takes X,Y,Z in metres\n";
                return 2;
            }
        } else if (a == "--rate" && has) {
            char *end = nullptr;
            rate = std::strtod(argv[++i], &end);
            if (*end || !(rate > 0 && rate <= 1000)) {
                std::cerr << "undertow-gz: --rate takes a frequency in (0, 1000] Hz\n";
                return 2;
            }
        } else if (a == "--vehicle" && has) {
            vehicles.push_back(argv[++i]);
        } else if (a == "--pose-topic" && has) {
            pose_pattern = argv[++i];
        } else if (a == "--clock-topic" && has) {
            clock_topic = argv[++i];
        } else {
            std::cerr << "undertow-gz: unexpected argument '" << a << "' (--help)\n";
            return 2;
        }
    }
    if (model_path.empty()) {
        std::cerr << "undertow-gz: needs --model MODEL.json (--help)\n";
        return 2;
    }
    undertow_env *env = nullptr;
    double epoch = 0;
    try {
        const nlohmann::json m = undertow::tools::read_model_file(model_path);
        const nlohmann::json cfg = m.value("config", nlohmann::json::object());
        epoch = undertow::tools::model_epoch(cfg, model_path);
        if (undertow_env_open(m["plugin"].get<std::string>().c_str(), cfg.dump().c_str(), nullptr,
                              &env) >= ENV_ERROR) {
            std::cerr << "undertow-gz: " << model_path << ": " << undertow_last_error(env) << "\n";
            undertow_env_destroy(env);
            return 1;
        }
    } catch (const std::exception &e) {
        std::cerr << "undertow-gz: " << e.what() << "\n";
        return 1;
    }
    if (!(undertow_plugin_get_info(undertow_env_plugin(env))->capabilities & ENV_CAP_CURRENTS)) {
        std::cerr << "undertow-gz: " << model_path << " is not a currents model\n";
        undertow_env_destroy(env);
        return 1;
    }

    Publisher publisher(env, epoch);
    ignition::transport::Node node;
    auto world = node.Advertise<ignition::msgs::Vector3d>("/ocean_current");
    if (!world) {
        std::cerr << "undertow-gz: cannot advertise /ocean_current\n";
        return 1;
    }
    std::mutex clock_mutex;
    bool have_clock = false;
    Stamp sim;
    if (!clock_topic.empty()) {
        std::function<void(const ignition::msgs::Clock &)> on_clock =
            [&](const ignition::msgs::Clock &c) {
                std::lock_guard<std::mutex> lock(clock_mutex);
                sim = {c.sim().sec(), c.sim().nsec()};
                have_clock = true;
            };
        if (!node.Subscribe(clock_topic, on_clock)) {
            std::cerr << "undertow-gz: cannot subscribe to " << clock_topic << "\n";
            return 1;
        }
    }
    auto now = [&]() {
        std::lock_guard<std::mutex> lock(clock_mutex);
        return clock_topic.empty() ? system_now() : sim;
    };
    std::vector<ignition::transport::Node::Publisher> per_vehicle;
    per_vehicle.reserve(vehicles.size());
    for (const std::string &name : vehicles) {
        per_vehicle.push_back(
            node.Advertise<ignition::msgs::Vector3d>("/model/" + name + "/ocean_current"));
        std::string topic = pose_pattern;
        if (const size_t k = topic.find("{name}"); k != std::string::npos)
            topic.replace(k, 6, name);
        ignition::transport::Node::Publisher *pub = &per_vehicle.back();
        std::function<void(const ignition::msgs::Pose &)> on_pose =
            [&, pub](const ignition::msgs::Pose &p) {
                // The pose's own stamp when it has one (a simulation's time).
                Stamp s = p.header().has_stamp()
                              ? Stamp{p.header().stamp().sec(), p.header().stamp().nsec()}
                              : now();
                const double xyz[3] = {p.position().x(), p.position().y(), p.position().z()};
                ignition::msgs::Vector3d out;
                if (publisher.fill(s, xyz, out)) pub->Publish(out);
            };
        if (!*pub || !node.Subscribe(topic, on_pose)) {
            std::cerr << "undertow-gz: cannot serve vehicle " << name << " (" << topic << ")\n";
            return 1;
        }
    }
    std::signal(SIGINT, [](int) { g_stop = true; });
    std::signal(SIGTERM, [](int) { g_stop = true; });
    std::cerr << "undertow-gz: /ocean_current at (" << at[0] << ", " << at[1] << ", " << at[2]
              << ") at " << rate << " Hz; " << vehicles.size() << " vehicle(s)\n";
    const auto period = std::chrono::duration<double>(1.0 / rate);
    auto next = std::chrono::steady_clock::now();
    while (!g_stop) {
        if (clock_topic.empty() || have_clock) {
            ignition::msgs::Vector3d out;
            if (publisher.fill(now(), at, out)) world.Publish(out);
        }
        next += std::chrono::duration_cast<std::chrono::steady_clock::duration>(period);
        std::this_thread::sleep_until(next);
    }
    undertow_env_destroy(env);
    return 0;
}
