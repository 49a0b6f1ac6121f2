// SDF <plugin> blocks, as UUV Simulator world files carry them, read with
// tinyxml2 into the same JSON tree the plugins validate.
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <map>
#include <sstream>

#include <tinyxml2.h>

#include "undertow/sdk/config.hpp"
#include "undertow/sdk/error.hpp"

namespace undertow {

namespace {

// Elements that configure the host (which links get the current, which
// topic it is published on, how often), not the ocean.
const char *const kHostOnly[] = {"current_obj", "update_rate", "flow_velocity_topic", "namespace",
                                 "link_name"};

bool parse_double(const std::string &s, double &out) {
    if (s.empty()) return false;
    const char *b = s.c_str();
    char *e = nullptr;
    errno = 0;
    out = std::strtod(b, &e);
    return e == b + s.size() && errno == 0;
}

nlohmann::json scalar_from_text(const std::string &raw) {
    std::string s = raw;
    size_t a = s.find_first_not_of(" \t\r\n"), z = s.find_last_not_of(" \t\r\n");
    s = a == std::string::npos ? "" : s.substr(a, z - a + 1);
    if (s == "true") return true;
    if (s == "false") return false;
    double d;
    if (parse_double(s, d)) {
        if (s.find_first_of(".eE") == std::string::npos && std::fabs(d) < 9.0e15)
            return static_cast<int64_t>(d);
        return d;
    }
    std::istringstream in(s);
    std::string tok;
    nlohmann::json arr = nlohmann::json::array();
    bool all_numbers = true;
    while (in >> tok) {
        if (!parse_double(tok, d)) {
            all_numbers = false;
            break;
        }
        arr.push_back(d);
    }
    if (all_numbers && arr.size() >= 2) return arr;
    return s;
}

nlohmann::json element_to_json(const tinyxml2::XMLElement *el, int depth) {
    if (depth > 32) throw Error(ENV_ERROR, "SDF configuration nests deeper than 32 elements");
    if (!el->FirstChildElement()) return scalar_from_text(el->GetText() ? el->GetText() : "");
    nlohmann::json obj = nlohmann::json::object();
    std::map<std::string, int> seen;
    for (const auto *c = el->FirstChildElement(); c; c = c->NextSiblingElement()) seen[c->Name()]++;
    for (const auto *c = el->FirstChildElement(); c; c = c->NextSiblingElement()) {
        nlohmann::json v = element_to_json(c, depth + 1);
        if (seen[c->Name()] > 1)
            obj[c->Name()].push_back(std::move(v));
        else
            obj[c->Name()] = std::move(v);
    }
    return obj;
}

} // namespace

nlohmann::json sdf_plugin_to_json(const std::string &xml, std::vector<std::string> &notes) {
    tinyxml2::XMLDocument doc;
    if (doc.Parse(xml.c_str(), xml.size()) != tinyxml2::XML_SUCCESS)
        throw Error(ENV_ERROR, std::string("SDF configuration is not well-formed XML: ") +
                                   (doc.ErrorStr() ? doc.ErrorStr() : "unknown error"));
    const tinyxml2::XMLElement *root = doc.RootElement();
    if (!root || std::string(root->Name()) != "plugin")
        throw Error(ENV_ERROR, "SDF configuration must be one <plugin> element, got <" +
                                   std::string(root ? root->Name() : "") + ">");
    // XML allows one root; tinyxml2 reads on past it, and a second <plugin>
    // was dropped without a word.
    if (const auto *second = root->NextSiblingElement())
        throw Error(ENV_ERROR, "SDF configuration must be one <plugin> element; a second <" +
                                   std::string(second->Name()) + "> follows it");
    nlohmann::json out = nlohmann::json::object();
    std::map<std::string, int> seen;
    for (const auto *c = root->FirstChildElement(); c; c = c->NextSiblingElement())
        seen[c->Name()]++;
    for (const auto *c = root->FirstChildElement(); c; c = c->NextSiblingElement()) {
        std::string name = c->Name();
        bool host_only = false;
        for (const char *h : kHostOnly) host_only |= name == h;
        if (host_only) {
            notes.push_back("SDF element <" + name +
                            "> configures the host (which links, topics, rates); Undertow "
                            "leaves it to the host");
            continue;
        }
        nlohmann::json v = element_to_json(c, 1);
        if (seen[name] > 1)
            out[name].push_back(std::move(v));
        else
            out[name] = std::move(v);
    }
    return out;
}

} // namespace undertow
