#include "records/heldout_join.hpp"

#include <cmath>
#include <string>

#include "undertow/sdk/error.hpp"

namespace undertow::diagnose {

namespace {

[[noreturn]] void refuse(const std::string &fit, const std::string &heldout,
                         const std::string &why) {
    throw Error(ENV_ERROR, "diagnose: --data " + fit + " and --heldout " + heldout + ": " + why);
}

template <class T> void append(std::vector<T> &to, const std::vector<T> &from) {
    to.insert(to.end(), from.begin(), from.end());
}

} // namespace

JoinedCurrentRecord join_heldout(const CurrentRecord &fit, const CurrentRecord &heldout) {
    auto fail = [&](const std::string &why) { refuse(fit.file, heldout.file, why); };
    if (fit.size() == 0 || heldout.size() == 0) fail("a file holds no measurement");
    if (fit.has_epoch != heldout.has_epoch)
        fail("one states the date its times count from and the other does not, so their times "
             "cannot be put on one clock");
    if (fit.has_latitude && heldout.has_latitude && std::fabs(fit.lat_deg - heldout.lat_deg) > 0.01)
        fail("measured at latitudes " + std::to_string(fit.lat_deg) + "° and " +
             std::to_string(heldout.lat_deg) +
             "°: one model's tide is not judged at another place");
    if (fit.u_std.empty() != heldout.u_std.empty())
        fail("one states each measurement's standard deviation and the other does not");
    JoinedCurrentRecord j;
    j.rec = fit;
    j.training = fit.size();
    if (!fit.has_latitude && heldout.has_latitude)
        j.rec.lat_deg = heldout.lat_deg, j.rec.has_latitude = true;
    const double shift = fit.has_epoch ? heldout.epoch_unix_s - fit.epoch_unix_s : 0.0;
    for (double t : heldout.t) j.rec.t.push_back(t + shift);
    append(j.rec.x, heldout.x);
    append(j.rec.y, heldout.y);
    append(j.rec.z, heldout.z);
    append(j.rec.u, heldout.u);
    append(j.rec.v, heldout.v);
    append(j.rec.u_std, heldout.u_std);
    append(j.rec.v_std, heldout.v_std);
    return j;
}

WaveRecord join_heldout(const WaveRecord &fit, const WaveRecord &heldout) {
    auto fail = [&](const std::string &why) { refuse(fit.file, heldout.file, why); };
    if (fit.computed || heldout.computed)
        fail("a solver's database is the answer held against the model, not a part of a record");
    if (fit.time_series != heldout.time_series)
        fail("one is a time series and the other a frequency table");
    if (fit.rows.empty() || heldout.rows.empty()) fail("a file holds no measurement");
    WaveRecord j = fit;
    for (WaveMeasurement &m : j.rows) m.part = 0;
    for (WaveMeasurement m : heldout.rows) {
        m.part = 1;
        j.rows.push_back(m);
    }
    return j;
}

} // namespace undertow::diagnose
