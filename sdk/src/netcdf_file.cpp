#include "undertow/sdk/netcdf_file.hpp"

#include <netcdf.h>

#include "undertow/sdk/error.hpp"
#include "undertow/sdk/netcdf_header_check.hpp"
#include "undertow/sdk/netcdf_lock.hpp"

namespace undertow {

NetcdfFile::NetcdfFile(std::string path, unsigned long long max_copy_bytes,
                       const std::string &holder)
    : lock_(netcdf_mutex()), path_(std::move(path)), contained_(path_, max_copy_bytes, holder) {
    std::string why;
    if (!check_classic_netcdf_header(contained_.open_path(), why))
        fail("", contained_.copied() ? "its classic copy: " + why : why);
    const int st = nc_open(contained_.open_path().c_str(), NC_NOWRITE, &id_);
    if (st != NC_NOERR) {
        id_ = -1;
        fail("", std::string("not a NetCDF file (") + nc_strerror(st) + ")");
    }
}

NetcdfFile::~NetcdfFile() {
    if (id_ >= 0) nc_close(id_);
}

void NetcdfFile::fail(const std::string &var, const std::string &what) const {
    throw Error(ENV_ERROR, path_ + (var.empty() ? "" : ": variable " + var) + ": " + what);
}

bool NetcdfFile::has(const std::string &var) const {
    int v = 0;
    return nc_inq_varid(id_, var.c_str(), &v) == NC_NOERR;
}

int NetcdfFile::var(const std::string &name) const {
    int v = 0;
    if (nc_inq_varid(id_, name.c_str(), &v) != NC_NOERR) fail(name, "missing");
    return v;
}

std::vector<std::string> NetcdfFile::dims(const std::string &name) const {
    const int v = var(name);
    int n = 0;
    nc_inq_varndims(id_, v, &n);
    if (n < 0 || n > NC_MAX_VAR_DIMS) fail(name, "bad dimension count");
    std::vector<int> ids(static_cast<size_t>(n));
    nc_inq_vardimid(id_, v, ids.data());
    std::vector<std::string> out;
    for (int d : ids) {
        char buf[NC_MAX_NAME + 1] = {};
        nc_inq_dimname(id_, d, buf);
        out.emplace_back(buf);
    }
    return out;
}

size_t NetcdfFile::dim_length(const std::string &name) const {
    int d = 0;
    size_t len = 0;
    if (nc_inq_dimid(id_, name.c_str(), &d) != NC_NOERR) fail("", "dimension " + name + " missing");
    nc_inq_dimlen(id_, d, &len);
    return len;
}

std::string NetcdfFile::text_attribute(const std::string &var_name, const std::string &att) const {
    const int v = var_name.empty() ? NC_GLOBAL : var(var_name);
    nc_type type = 0;
    size_t len = 0;
    if (nc_inq_att(id_, v, att.c_str(), &type, &len) != NC_NOERR) return "";
    if (type == NC_CHAR && len < 4096) {
        std::string s(len, '\0');
        nc_get_att_text(id_, v, att.c_str(), s.data());
        return s.c_str(); // up to a NUL some writers count in the length
    }
    if (type == NC_STRING && len == 1) {
        char *p = nullptr;
        nc_get_att_string(id_, v, att.c_str(), &p);
        std::string s = p ? p : "";
        nc_free_string(1, &p);
        return s;
    }
    return "";
}

} // namespace undertow
