// undertow-netcdf-probe FILE PARENT_PID: reads every dimension, attribute and
// variable of a NetCDF file and exits 0, or 3 when the library refuses the
// file; any other end (a signal, a sanitizer's exit code) is a crash the
// caller reports (netcdf_probe.hpp). Started by a plugin, not by users.
#include <netcdf.h>
#include <sys/prctl.h>
#include <unistd.h>

#include <csignal>
#include <cstdlib>
#include <string>
#include <vector>

namespace {

constexpr int kRead = 0, kRefused = 3, kUsage = 2;
// What one variable may hold for the probe to read it (the readers refuse
// more before reading anyway).
constexpr size_t kValuesMax = size_t{1} << 26;

// _exit: no atexit handlers, so no leak report of the library's counts as a
// verdict on the file.
[[noreturn]] void finish(int code) { _exit(code); }

void read_attributes(int nc, int var, int count) {
    for (int a = 0; a < count; ++a) {
        char name[NC_MAX_NAME + 1] = {};
        nc_type type = 0;
        size_t len = 0;
        if (nc_inq_attname(nc, var, a, name) != NC_NOERR) continue;
        if (nc_inq_att(nc, var, name, &type, &len) != NC_NOERR || len > kValuesMax) continue;
        if (type == NC_STRING) {
            std::vector<char *> s(len);
            if (len && nc_get_att_string(nc, var, name, s.data()) == NC_NOERR)
                nc_free_string(len, s.data());
        } else if (type == NC_CHAR) {
            std::vector<char> s(len + 1);
            nc_get_att_text(nc, var, name, s.data());
        } else {
            std::vector<double> v(len + 1);
            nc_get_att_double(nc, var, name, v.data());
        }
    }
}

} // namespace

int main(int argc, char **argv) {
    if (argc != 3) finish(kUsage);
    // Dies with the process that started it; a parent already gone ends it now.
    prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (getppid() != static_cast<pid_t>(std::atol(argv[2]))) finish(kUsage);
    int nc = -1;
    if (nc_open(argv[1], NC_NOWRITE, &nc) != NC_NOERR) finish(kRefused);
    int ndims = 0, nvars = 0, natts = 0, unlimited = -1;
    if (nc_inq(nc, &ndims, &nvars, &natts, &unlimited) != NC_NOERR) finish(kRefused);
    for (int d = 0; d < ndims; ++d) {
        char name[NC_MAX_NAME + 1] = {};
        size_t len = 0;
        nc_inq_dim(nc, d, name, &len);
    }
    read_attributes(nc, NC_GLOBAL, natts);
    for (int v = 0; v < nvars; ++v) {
        char name[NC_MAX_NAME + 1] = {};
        nc_type type = 0;
        int vdims = 0, vatts = 0;
        int dim_ids[NC_MAX_VAR_DIMS] = {};
        if (nc_inq_var(nc, v, name, &type, &vdims, dim_ids, &vatts) != NC_NOERR) continue;
        read_attributes(nc, v, vatts);
        size_t total = 1;
        bool small = vdims >= 0 && vdims <= NC_MAX_VAR_DIMS;
        for (int k = 0; small && k < vdims; ++k) {
            size_t len = 0;
            nc_inq_dimlen(nc, dim_ids[k], &len);
            if (len > 0 && total > kValuesMax / len) small = false;
            total *= len;
        }
        if (!small || total == 0) continue;
        if (type == NC_STRING) {
            std::vector<char *> s(total);
            if (nc_get_var_string(nc, v, s.data()) == NC_NOERR) nc_free_string(total, s.data());
        } else if (type == NC_CHAR) {
            std::vector<char> s(total);
            nc_get_var_text(nc, v, s.data());
        } else {
            std::vector<double> x(total);
            nc_get_var_double(nc, v, x.data());
        }
    }
    nc_close(nc);
    finish(kRead);
}
