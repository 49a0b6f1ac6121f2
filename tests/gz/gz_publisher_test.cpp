// undertow-gz on real Gazebo transport: a transport node of the test's own
// subscribes to what it publishes and checks each value against the C ABI at
// the stamped time and the point, bit for bit.
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <bit>
#include <chrono>
#include <condition_variable>
#include <cstdlib>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include <ignition/msgs/pose.pb.h>
#include <ignition/msgs/vector3d.pb.h>
#include <ignition/transport/Node.hh>

#include "undertow/loader.h"

extern char **environ;

namespace {

struct Child {
    pid_t pid = -1;
    ~Child() {
        if (pid > 0) {
            kill(pid, SIGTERM);
            int st = 0;
            waitpid(pid, &st, 0);
        }
    }
};

double model_t(const ignition::msgs::Header &h) {
    return static_cast<double>(h.stamp().sec()) + static_cast<double>(h.stamp().nsec()) * 1e-9;
}

void expect_abi_value(const ignition::msgs::Vector3d &m, const double xyz[3]) {
    undertow_env *env = nullptr;
    ASSERT_LT(undertow_env_open("vortex", "{}", nullptr, &env), ENV_ERROR);
    double uvw[3];
    ASSERT_LT(undertow_env_current_eval(env, model_t(m.header()), 1, xyz, uvw), ENV_DISCARD);
    undertow_env_destroy(env);
    EXPECT_EQ(std::bit_cast<uint64_t>(m.x()), std::bit_cast<uint64_t>(uvw[0]));
    EXPECT_EQ(std::bit_cast<uint64_t>(m.y()), std::bit_cast<uint64_t>(uvw[1]));
    EXPECT_EQ(std::bit_cast<uint64_t>(m.z()), std::bit_cast<uint64_t>(uvw[2]));
}

} // namespace

TEST(GzPublisher, PublishesTheAbiCurrentAtItsPointAndAtEachVehicle) {
    // A partition of the test's own on loopback: parallel runs never meet.
    const std::string partition = "undertow_test_" + std::to_string(getpid());
    setenv("IGN_IP", "127.0.0.1", 1);
    setenv("IGN_PARTITION", partition.c_str(), 1);
    setenv("UNDERTOW_PLUGIN_PATH", UNDERTOW_PLUGIN_DIR, 1);

    std::mutex mu;
    std::condition_variable cv;
    std::optional<ignition::msgs::Vector3d> world, vehicle;
    ignition::transport::Node node;
    std::function<void(const ignition::msgs::Vector3d &)> on_world =
        [&](const ignition::msgs::Vector3d &m) {
            std::lock_guard<std::mutex> lock(mu);
            world = m;
            cv.notify_all();
        };
    std::function<void(const ignition::msgs::Vector3d &)> on_vehicle =
        [&](const ignition::msgs::Vector3d &m) {
            std::lock_guard<std::mutex> lock(mu);
            if (m.header().stamp().sec() == 4242) vehicle = m;
            cv.notify_all();
        };
    ASSERT_TRUE(node.Subscribe("/ocean_current", on_world));
    ASSERT_TRUE(node.Subscribe("/model/rexrov/ocean_current", on_vehicle));
    auto pose_pub = node.Advertise<ignition::msgs::Pose>("/model/rexrov/pose");
    ASSERT_TRUE(pose_pub);

    const std::string exe = UNDERTOW_GZ_EXE,
                      model = UNDERTOW_SOURCE_DIR "/examples/configs/vortex_default.json";
    std::vector<std::string> args = {exe,      "--model", model,       "--at",  "5,-3,-2",
                                     "--rate", "20",      "--vehicle", "rexrov"};
    std::vector<char *> argv;
    for (auto &a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    Child child;
    ASSERT_EQ(posix_spawn(&child.pid, exe.c_str(), nullptr, nullptr, argv.data(), environ), 0);

    std::unique_lock<std::mutex> lock(mu);
    ASSERT_TRUE(cv.wait_for(lock, std::chrono::seconds(30), [&] { return world.has_value(); }))
        << "nothing on /ocean_current";
    const double at[3] = {5, -3, -2};
    expect_abi_value(*world, at);

    // A pose with a stamp of its own: the answer is evaluated at that time.
    ignition::msgs::Pose p;
    p.mutable_header()->mutable_stamp()->set_sec(4242);
    p.mutable_header()->mutable_stamp()->set_nsec(987654321);
    p.mutable_position()->set_x(-120.5);
    p.mutable_position()->set_y(33.25);
    p.mutable_position()->set_z(-7.5);
    for (int i = 0; i < 100 && !vehicle; ++i) {
        lock.unlock();
        pose_pub.Publish(p);
        lock.lock();
        cv.wait_for(lock, std::chrono::milliseconds(100), [&] { return vehicle.has_value(); });
    }
    ASSERT_TRUE(vehicle.has_value()) << "no answer on /model/rexrov/ocean_current";
    EXPECT_EQ(vehicle->header().stamp().nsec(), 987654321);
    const double xyz[3] = {-120.5, 33.25, -7.5};
    expect_abi_value(*vehicle, xyz);
}
