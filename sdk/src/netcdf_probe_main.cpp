// undertow-netcdf-probe IN OUT LIMIT_BYTES PARENT_PID: reads every dimension,
// attribute and variable of the NetCDF file IN (the root group) and writes
// them as a classic CDF-5 file OUT (netcdf_probe.hpp says how strings are
// kept). Exits 0 when written, 3 when the library refuses to open IN, 4 when
// its values take more than LIMIT_BYTES, 5 when OUT cannot be written, 6 when
// a part of IN cannot be read; any other end (a signal, a sanitizer's
// exit code) is a crash the caller reports. Started by a plugin, not by users.
#include <netcdf.h>
#include <sys/prctl.h>
#include <unistd.h>

#include <algorithm>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

namespace {

constexpr int kWritten = 0, kUsage = 2, kRefused = 3, kTooLarge = 4, kWriteFailed = 5,
              kUnreadable = 6;

// _exit: no atexit handlers, so no leak report of the library's counts as a
// verdict on the file.
[[noreturn]] void finish(int code) { _exit(code); }

void check(int status, int code) {
    if (status != NC_NOERR) finish(code);
}

// Attributes of one variable (or the file), strings as text.
void copy_attributes(int in, int in_var, int out, int out_var, int count, bool skip_fill) {
    for (int a = 0; a < count; ++a) {
        char name[NC_MAX_NAME + 1] = {};
        nc_type type = 0;
        size_t len = 0;
        check(nc_inq_attname(in, in_var, a, name), kUnreadable);
        check(nc_inq_att(in, in_var, name, &type, &len), kUnreadable);
        if (skip_fill && std::strcmp(name, "_FillValue") == 0) continue;
        if (std::strncmp(name, "_Netcdf4", 8) == 0 || std::strcmp(name, "_NCProperties") == 0)
            continue;
        if (type == NC_STRING) {
            std::vector<char *> s(len);
            if (len && nc_get_att_string(in, in_var, name, s.data()) != NC_NOERR) continue;
            std::string text;
            for (size_t i = 0; i < len; ++i)
                text += (i ? "\n" : "") + std::string(s[i] ? s[i] : "");
            if (len) nc_free_string(len, s.data());
            check(nc_put_att_text(out, out_var, name, text.size(), text.c_str()), kWriteFailed);
        } else if (type <= NC_UINT64) {
            check(nc_copy_att(in, in_var, name, out, out_var), kWriteFailed);
        }
    }
}

struct Variable {
    int in_id = 0, out_id = 0, ndims = 0;
    nc_type type = 0;
    std::vector<size_t> shape;
    size_t strlen = 0; // for a string variable: its longest string, plus one
};

} // namespace

int main(int argc, char **argv) {
    if (argc != 5) finish(kUsage);
    // Dies with the process that started it; a parent already gone ends it now.
    prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (getppid() != static_cast<pid_t>(std::atol(argv[4]))) finish(kUsage);
    const unsigned long long limit = std::strtoull(argv[3], nullptr, 10);
    int in = -1, out = -1;
    check(nc_open(argv[1], NC_NOWRITE, &in), kRefused);
    int ndims = 0, nvars = 0, natts = 0;
    check(nc_inq_dimids(in, &ndims, nullptr, 0), kUnreadable);
    std::vector<int> dim_ids(static_cast<size_t>(ndims));
    if (ndims) check(nc_inq_dimids(in, &ndims, dim_ids.data(), 0), kUnreadable);
    check(nc_inq_varids(in, &nvars, nullptr), kUnreadable);
    std::vector<int> var_ids(static_cast<size_t>(nvars));
    if (nvars) check(nc_inq_varids(in, &nvars, var_ids.data()), kUnreadable);
    check(nc_inq_natts(in, &natts), kUnreadable);

    check(nc_create(argv[2], NC_CDF5 | NC_NOCLOBBER, &out), kWriteFailed);
    int largest_dim = -1;
    for (int d : dim_ids) largest_dim = std::max(largest_dim, d);
    std::vector<int> out_dim(static_cast<size_t>(largest_dim + 1), -1);
    std::vector<size_t> dim_len(out_dim.size(), 0);
    for (int d : dim_ids) {
        char name[NC_MAX_NAME + 1] = {};
        size_t len = 0;
        check(nc_inq_dim(in, d, name, &len), kUnreadable);
        check(nc_def_dim(out, name, len, &out_dim[static_cast<size_t>(d)]), kWriteFailed);
        dim_len[static_cast<size_t>(d)] = len;
    }
    copy_attributes(in, NC_GLOBAL, out, NC_GLOBAL, natts, false);
    unsigned long long bytes = 0;
    std::vector<Variable> vars;
    for (int v : var_ids) {
        Variable var;
        var.in_id = v;
        char name[NC_MAX_NAME + 1] = {};
        int dims[NC_MAX_VAR_DIMS] = {}, vatts = 0;
        check(nc_inq_var(in, v, name, &var.type, &var.ndims, dims, &vatts), kUnreadable);
        if (var.type > NC_STRING) continue; // user-defined types: no classic form
        size_t count = 1;
        std::vector<int> od;
        for (int k = 0; k < var.ndims; ++k) {
            if (dims[k] < 0 || static_cast<size_t>(dims[k]) >= out_dim.size() ||
                out_dim[static_cast<size_t>(dims[k])] < 0)
                finish(kUnreadable); // a dimension of another group
            var.shape.push_back(dim_len[static_cast<size_t>(dims[k])]);
            od.push_back(out_dim[static_cast<size_t>(dims[k])]);
            count *= var.shape.back();
        }
        nc_type out_type = var.type;
        if (var.type == NC_STRING) {
            std::vector<char *> s(count);
            if (count && nc_get_var_string(in, v, s.data()) != NC_NOERR) finish(kUnreadable);
            var.strlen = 1;
            for (char *p : s) var.strlen = std::max(var.strlen, (p ? std::strlen(p) : 0) + 1);
            if (count) nc_free_string(count, s.data());
            int strdim = -1;
            check(nc_def_dim(out, (std::string(name) + "_strlen").c_str(), var.strlen, &strdim),
                  kWriteFailed);
            od.push_back(strdim);
            out_type = NC_CHAR;
            bytes += count * var.strlen;
        } else {
            size_t size = 0;
            check(nc_inq_type(in, var.type, nullptr, &size), kUnreadable);
            bytes += count * size;
        }
        if (bytes > limit) finish(kTooLarge);
        check(nc_def_var(out, name, out_type, static_cast<int>(od.size()), od.data(), &var.out_id),
              kWriteFailed);
        copy_attributes(in, v, out, var.out_id, vatts, var.type == NC_STRING);
        vars.push_back(std::move(var));
    }
    check(nc_enddef(out), kWriteFailed);
    // The values, a slice of the first dimension at a time.
    for (const Variable &var : vars) {
        size_t slice = 1;
        for (size_t k = 1; k < var.shape.size(); ++k) slice *= var.shape[k];
        const size_t slices = var.shape.empty() ? 1 : var.shape[0];
        std::vector<size_t> start(var.shape.size(), 0), count = var.shape;
        if (!count.empty()) count[0] = 1;
        for (size_t i = 0; i < slices; ++i) {
            if (!start.empty()) start[0] = i;
            if (var.type == NC_STRING) {
                std::vector<char *> s(slice);
                if (slice && nc_get_vara_string(in, var.in_id, start.data(), count.data(),
                                                s.data()) != NC_NOERR)
                    finish(kUnreadable);
                std::vector<char> text(slice * var.strlen, '\0');
                for (size_t j = 0; j < slice; ++j)
                    if (s[j]) std::memcpy(&text[j * var.strlen], s[j], std::strlen(s[j]));
                if (slice) nc_free_string(slice, s.data());
                std::vector<size_t> st = start, ct = count;
                st.push_back(0), ct.push_back(var.strlen);
                check(nc_put_vara_text(out, var.out_id, st.data(), ct.data(), text.data()),
                      kWriteFailed);
            } else {
                size_t size = 0;
                nc_inq_type(in, var.type, nullptr, &size);
                std::vector<unsigned char> buffer(std::max<size_t>(1, slice * size));
                if (slice == 0) continue;
                check(nc_get_vara(in, var.in_id, start.data(), count.data(), buffer.data()),
                      kUnreadable);
                check(nc_put_vara(out, var.out_id, start.data(), count.data(), buffer.data()),
                      kWriteFailed);
            }
        }
    }
    check(nc_close(out), kWriteFailed);
    nc_close(in);
    finish(kWritten);
}
