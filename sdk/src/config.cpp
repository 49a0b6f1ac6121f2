#include "undertow/sdk/config.hpp"

#include <set>

#include "undertow/sdk/limits.hpp"

#include <cmath>
#include <sstream>

#include "undertow/sdk/error.hpp"

namespace undertow {

namespace {

const char *type_name(const nlohmann::json &v) {
    switch (v.type()) {
    case nlohmann::json::value_t::null:
        return "null";
    case nlohmann::json::value_t::object:
        return "an object";
    case nlohmann::json::value_t::array:
        return "an array";
    case nlohmann::json::value_t::string:
        return "a string";
    case nlohmann::json::value_t::boolean:
        return "a boolean";
    case nlohmann::json::value_t::number_integer:
    case nlohmann::json::value_t::number_unsigned:
    case nlohmann::json::value_t::number_float:
        return "a number";
    default:
        return "an unsupported value";
    }
}

std::string format_number(double x) {
    std::ostringstream s;
    s.precision(12);
    s << x;
    return s.str();
}

} // namespace

Config::Config(std::shared_ptr<State> state, const nlohmann::json *node, std::string prefix)
    : state_(std::move(state)), node_(node), prefix_(std::move(prefix)) {}

Config Config::from_json(nlohmann::json value) {
    if (!value.is_object())
        throw Error(ENV_ERROR,
                    std::string("configuration must be a JSON object, got ") + type_name(value));
    auto state = std::make_shared<State>();
    state->root = std::move(value);
    const nlohmann::json *root = &state->root;
    return Config(state, root, "");
}

namespace {

// The door's rules as a SAX handler: linear in the text, and nothing built.
// A syntax error stops it quietly; the parse after it says what and where.
class DoorRules : public nlohmann::json_sax<nlohmann::json> {
  public:
    bool null() override { return value(); }
    bool boolean(bool) override { return value(); }
    bool number_integer(number_integer_t) override { return value(); }
    bool number_unsigned(number_unsigned_t) override { return value(); }
    bool number_float(number_float_t, const string_t &) override { return value(); }
    bool string(string_t &) override { return value(); }
    bool binary(binary_t &) override { return value(); }
    bool start_object(std::size_t) override {
        open();
        keys_.emplace_back();
        return true;
    }
    bool key(string_t &k) override {
        if (!keys_.empty() && !keys_.back().insert(k).second)
            throw Error(ENV_ERROR, "configuration key '" + k + "' appears twice in one object");
        return true;
    }
    bool end_object() override {
        if (!keys_.empty()) keys_.pop_back();
        --depth_;
        return true;
    }
    bool start_array(std::size_t) override {
        open();
        return true;
    }
    bool end_array() override {
        --depth_;
        return true;
    }
    bool parse_error(std::size_t, const std::string &,
                     const nlohmann::detail::exception &) override {
        return false;
    }

  private:
    // A value inside as many containers as a container may be opened in.
    bool value() const {
        if (depth_ > limits::kConfigNestingMax) too_deep();
        return true;
    }
    void open() {
        value();
        ++depth_;
    }
    [[noreturn]] static void too_deep() {
        throw Error(ENV_ERROR, "configuration nests deeper than " +
                                   std::to_string(limits::kConfigNestingMax) + " levels");
    }
    int depth_ = 0;
    std::vector<std::set<std::string>> keys_;
};

} // namespace

Config Config::parse(const std::string &text) {
    size_t first = text.find_first_not_of(" \t\r\n");
    if (first != std::string::npos && text[first] == '<') {
        std::vector<std::string> notes;
        nlohmann::json j = sdf_plugin_to_json(text, notes);
        Config c = from_json(std::move(j));
        c.state_->notes = std::move(notes);
        return c;
    }
    // Two rules at the door, for every plugin: nesting is shallow (a config
    // nested thousands deep overflowed the stack of the source builder), and
    // a key appears once per object (JSON would let the last one win
    // silently). Checked by a SAX pass before the document is built: the
    // library's parser with a callback is quadratic in an array's length
    // (10^6 sources parsed for minutes before their limit was checked).
    DoorRules rules;
    try {
        nlohmann::json::sax_parse(text, &rules);
    } catch (const nlohmann::json::exception &e) {
        throw Error(ENV_ERROR, std::string("configuration is not valid JSON: ") + e.what());
    }
    nlohmann::json j;
    try {
        j = nlohmann::json::parse(text);
    } catch (const nlohmann::json::exception &e) {
        // parse_error, and out_of_range for numbers beyond double (found by fuzz_sdf).
        throw Error(ENV_ERROR, std::string("configuration is not valid JSON: ") + e.what());
    }
    return from_json(std::move(j));
}

std::string Config::path_of(const std::string &key) const {
    return prefix_.empty() ? key : prefix_ + "." + key;
}

void Config::fail(const std::string &key, const std::string &what) const {
    throw Error(ENV_ERROR, "config key '" + path_of(key) + "': " + what);
}

const nlohmann::json *Config::find(const std::string &key) const {
    if (!node_ || !node_->is_object()) return nullptr;
    auto it = node_->find(key);
    if (it == node_->end()) return nullptr;
    return &*it;
}

bool Config::has(const std::string &key) const { return find(key) != nullptr; }

double Config::number(const std::string &key, double fallback, double min, double max) const {
    state_->leaves.insert(path_of(key));
    const nlohmann::json *v = find(key);
    if (!v) return fallback;
    if (!v->is_number()) fail(key, std::string("expected a number, got ") + type_name(*v));
    double x = v->get<double>();
    if (!std::isfinite(x) || x < min || x > max)
        fail(key, format_number(x) + " is out of range [" + format_number(min) + ", " +
                      format_number(max) + "]");
    return x;
}

int64_t Config::integer(const std::string &key, int64_t fallback, int64_t min, int64_t max) const {
    state_->leaves.insert(path_of(key));
    const nlohmann::json *v = find(key);
    if (!v) return fallback;
    int64_t x = 0;
    // Unsigned first: nlohmann counts an unsigned number as an integer too,
    // and 2^64 - 1 read as int64_t was reported as "-1".
    if (v->is_number_unsigned()) {
        uint64_t u = v->get<uint64_t>();
        if (u > static_cast<uint64_t>(INT64_MAX))
            fail(key, std::to_string(u) + " is out of range [" + std::to_string(min) + ", " +
                          std::to_string(max) + "]");
        x = static_cast<int64_t>(u);
    } else if (v->is_number_integer()) {
        x = v->get<int64_t>();
    } else if (v->is_number_float()) {
        double d = v->get<double>();
        if (!(std::floor(d) == d) || std::fabs(d) > 9.0e15)
            fail(key, "expected an integer, got " + format_number(d));
        x = static_cast<int64_t>(d);
    } else {
        fail(key, std::string("expected an integer, got ") + type_name(*v));
    }
    if (x < min || x > max)
        fail(key, std::to_string(x) + " is out of range [" + std::to_string(min) + ", " +
                      std::to_string(max) + "]");
    return x;
}

bool Config::boolean(const std::string &key, bool fallback) const {
    state_->leaves.insert(path_of(key));
    const nlohmann::json *v = find(key);
    if (!v) return fallback;
    if (!v->is_boolean()) fail(key, std::string("expected true or false, got ") + type_name(*v));
    return v->get<bool>();
}

std::string Config::text(const std::string &key, const std::string &fallback) const {
    state_->leaves.insert(path_of(key));
    const nlohmann::json *v = find(key);
    if (!v) return fallback;
    if (!v->is_string()) fail(key, std::string("expected a string, got ") + type_name(*v));
    return v->get<std::string>();
}

std::string Config::choice(const std::string &key, const std::string &fallback,
                           std::initializer_list<const char *> allowed) const {
    std::string s = text(key, fallback);
    std::string list;
    for (const char *a : allowed) {
        if (s == a) return s;
        list += list.empty() ? "" : ", ";
        list += std::string("\"") + a + "\"";
    }
    fail(key, "\"" + s + "\" is not one of " + list);
}

std::vector<double> Config::numbers(const std::string &key, const std::vector<double> &fallback,
                                    size_t count, double min, double max) const {
    state_->leaves.insert(path_of(key));
    const nlohmann::json *v = find(key);
    if (!v) return fallback;
    if (!v->is_array() || v->size() != count)
        fail(key, "expected an array of " + std::to_string(count) + " numbers, got " +
                      (v->is_array() ? "an array of " + std::to_string(v->size())
                                     : std::string(type_name(*v))));
    std::vector<double> out;
    for (size_t i = 0; i < count; ++i) {
        const auto &e = (*v)[i];
        if (!e.is_number())
            fail(key, "element " + std::to_string(i) + " is " + type_name(e) + ", not a number");
        double x = e.get<double>();
        if (!std::isfinite(x) || x < min || x > max)
            fail(key, "element " + std::to_string(i) + " = " + format_number(x) +
                          " is out of range [" + format_number(min) + ", " + format_number(max) +
                          "]");
        out.push_back(x);
    }
    return out;
}

std::pair<double, double> Config::interval(const std::string &key,
                                           std::pair<double, double> fallback, double min,
                                           double max) const {
    const nlohmann::json *v = find(key);
    if (v && v->is_number()) {
        double x = number(key, 0.0, min, max);
        return {x, x};
    }
    if (!v) {
        state_->leaves.insert(path_of(key));
        return fallback;
    }
    std::vector<double> p = numbers(key, {}, 2, min, max);
    if (p[0] > p[1])
        fail(key,
             "lower bound " + format_number(p[0]) + " exceeds upper bound " + format_number(p[1]));
    return {p[0], p[1]};
}

Config Config::child(const std::string &key) const {
    const nlohmann::json *v = find(key);
    std::string full = path_of(key);
    state_->objects.insert(full);
    if (v && !v->is_object()) fail(key, std::string("expected an object, got ") + type_name(*v));
    return Config(state_, v, full);
}

std::vector<Config> Config::list(const std::string &key) const {
    const nlohmann::json *v = find(key);
    std::string full = path_of(key);
    state_->objects.insert(full);
    std::vector<Config> out;
    if (!v) return out;
    if (!v->is_array())
        fail(key, std::string("expected an array of objects, got ") + type_name(*v));
    for (size_t i = 0; i < v->size(); ++i) {
        if (!(*v)[i].is_object())
            fail(key,
                 "element " + std::to_string(i) + " is " + type_name((*v)[i]) + ", not an object");
        std::string elem = full + "[" + std::to_string(i) + "]";
        state_->objects.insert(elem);
        out.push_back(Config(state_, &(*v)[i], elem));
    }
    return out;
}

void Config::check_node(const nlohmann::json &node, const std::string &prefix) const {
    for (auto it = node.begin(); it != node.end(); ++it) {
        std::string full = prefix.empty() ? it.key() : prefix + "." + it.key();
        if (state_->leaves.count(full)) continue;
        if (state_->objects.count(full) && it->is_object()) {
            check_node(*it, full);
            continue;
        }
        if (state_->objects.count(full) && it->is_array()) {
            for (size_t i = 0; i < it->size(); ++i)
                if ((*it)[i].is_object())
                    check_node((*it)[i], full + "[" + std::to_string(i) + "]");
            continue;
        }
        throw Error(ENV_ERROR, "config key '" + full + "' is unknown");
    }
}

void Config::check_all_keys_used() const { check_node(state_->root, ""); }

} // namespace undertow
