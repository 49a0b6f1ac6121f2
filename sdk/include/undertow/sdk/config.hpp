// Configuration reading with the rules every plugin shares: each key has a
// documented default, a wrong type or range is an error naming the key, and
// any key nobody read is reported as unknown when the model is built.
#pragma once

#include <array>
#include <cstdint>
#include <initializer_list>
#include <memory>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

namespace undertow {

class Config {
  public:
    // Parses a JSON object, or an SDF <plugin> element when the first
    // non-blank character is '<'. Throws undertow::Error on malformed input.
    static Config parse(const std::string &text);
    static Config from_json(nlohmann::json value);

    bool has(const std::string &key) const;

    double number(const std::string &key, double fallback, double min, double max) const;
    int64_t integer(const std::string &key, int64_t fallback, int64_t min, int64_t max) const;
    bool boolean(const std::string &key, bool fallback) const;
    std::string choice(const std::string &key, const std::string &fallback,
                       std::initializer_list<const char *> allowed) const;
    std::string text(const std::string &key, const std::string &fallback) const;
    std::vector<double> numbers(const std::string &key, const std::vector<double> &fallback,
                                size_t count, double min, double max) const;
    // An interval [lo, hi] with lo <= hi; a single number means [x, x].
    std::pair<double, double> interval(const std::string &key, std::pair<double, double> fallback,
                                       double min, double max) const;

    // A nested object; empty when the key is absent.
    Config child(const std::string &key) const;
    // An array of objects; empty when the key is absent.
    std::vector<Config> list(const std::string &key) const;

    // Throws undertow::Error naming the first key no reader asked for.
    void check_all_keys_used() const;

    // Host-side SDF elements that were dropped on purpose, for the log.
    const std::vector<std::string> &notes() const { return state_->notes; }

    const nlohmann::json &raw() const { return *node_; }
    std::string path_of(const std::string &key) const;

  private:
    struct State {
        nlohmann::json root;
        std::set<std::string> leaves;  // full paths read as values
        std::set<std::string> objects; // full paths opened with child()
        std::vector<std::string> notes;
    };
    Config(std::shared_ptr<State> state, const nlohmann::json *node, std::string prefix);
    const nlohmann::json *find(const std::string &key) const;
    [[noreturn]] void fail(const std::string &key, const std::string &what) const;
    void check_node(const nlohmann::json &node, const std::string &prefix) const;

    std::shared_ptr<State> state_;
    const nlohmann::json *node_;
    std::string prefix_;
};

// Turns an SDF <plugin> element into the JSON a Config reads: nested
// elements become objects, repeated elements arrays, and text becomes a
// bool, a number, a list of numbers or a string. Throws undertow::Error.
nlohmann::json sdf_plugin_to_json(const std::string &xml, std::vector<std::string> &notes);

} // namespace undertow
