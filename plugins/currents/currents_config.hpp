// Configuration of libundertow_currents.so -> a ComposedCurrent.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "composed_current.hpp"
#include "undertow/currents/sensor_response.hpp"
#include "undertow/sdk/config.hpp"
#include "undertow/sdk/log.hpp"

namespace undertow::currents {

struct BuiltModel {
    std::unique_ptr<ComposedCurrent> current;
    double epoch_unix_s = 0;
    SensorResponse sensor;          // what the instrument does to the velocity it reports
    std::vector<std::string> notes; // what was read and decided, for the log
};

BuiltModel build_currents(const Config &config);

} // namespace undertow::currents
