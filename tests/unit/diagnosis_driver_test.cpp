// The five steps on a domain of the test's own, a scalar record whose
// model is a constant: what a third domain has to write, and that the
// driver names a hidden offset, measures the extended model as the domain
// runs it, and names nothing in pure noise.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "common/diagnosis_driver.hpp"

using namespace undertow::diagnose;

namespace {

using cplx = std::complex<double>;

class ConstantDomain final : public DiagnosisDomain {
  public:
    explicit ConstantDomain(std::vector<double> y) : y_(std::move(y)) {}

    void simulate_baseline(Diagnosis &d) override {
        d.rms_unit = "m";
        d.data = {{"samples", y_.size()}, {"training", train()}};
        d.baseline = {{"model", model_}};
    }

    CauseProblem cause_problem() override {
        CauseProblem p;
        p.effects = {"offset"};
        p.residual = residual(model_);
        p.heldout_mse = heldout_mse(model_);
        p.judging.weight.assign(y_.size(), 1.0);
        for (size_t i = train(); i < y_.size(); ++i) p.judging.heldout.push_back(i);
        p.search.trial = [this](const std::string &) {
            EffectTrial t;
            t.fitted = true;
            t.heldout_mse = heldout_mse(fitted());
            t.residual = residual(fitted());
            t.parameters = {{"offset_m", fitted()}};
            return t;
        };
        p.search.name = [this](const std::string &) {
            model_ = fitted();
            NamedCause c;
            c.heldout_mse = heldout_mse(model_);
            c.residual = residual(model_);
            c.parameters = {{"offset_m", model_}};
            c.evidence = "the training mean";
            return c;
        };
        return p;
    }

    nlohmann::json final_parameters(size_t, const std::string &) const override {
        return {{"offset_m", model_}};
    }
    nlohmann::json extended_model() const override { return {{"constant", model_}}; }

    void measure_extended(const nlohmann::json &extended, Diagnosis &d) override {
        d.heldout_rms_after = std::sqrt(heldout_mse(extended["constant"].get<double>()));
        d.unexplained = {{"judged", false}};
    }
    std::string write_report(const std::string &, bool, const Diagnosis &) const override {
        return "";
    }

  private:
    size_t train() const { return 7 * y_.size() / 10; }
    double fitted() const {
        double s = 0;
        for (size_t i = 0; i < train(); ++i) s += y_[i];
        return s / static_cast<double>(train());
    }
    std::vector<cplx> residual(double m) const {
        std::vector<cplx> r(y_.size());
        for (size_t i = 0; i < y_.size(); ++i) r[i] = y_[i] - m;
        return r;
    }
    double heldout_mse(double m) const {
        double s = 0;
        for (size_t i = train(); i < y_.size(); ++i) s += (y_[i] - m) * (y_[i] - m);
        return s / static_cast<double>(y_.size() - train());
    }

    std::vector<double> y_;
    double model_ = 0;
};

std::vector<double> record(double offset, uint32_t seed) {
    std::mt19937 g(seed);
    std::normal_distribution<double> noise(0, 0.1);
    std::vector<double> y(400);
    for (auto &v : y) v = offset + noise(g);
    return y;
}

} // namespace

TEST(DiagnosisDriver, NamesAHiddenOffsetAndMeasuresTheExtendedModelAsTheDomainRunsIt) {
    ConstantDomain domain(record(0.5, 3));
    const Diagnosis d = run_diagnosis(domain, DiagnoseOptions{});
    ASSERT_EQ(d.causes.size(), 1u);
    EXPECT_EQ(d.causes[0].effect, "offset");
    EXPECT_NEAR(d.causes[0].parameters["offset_m"].get<double>(), 0.5, 0.03); // 0.1/√280 ≈ 0.006
    EXPECT_NEAR(d.heldout_rms_before, 0.51, 0.02);
    EXPECT_NEAR(d.heldout_rms_after, 0.1, 0.015);
    EXPECT_EQ(d.extended_config["constant"], d.causes[0].parameters["offset_m"]);
    const nlohmann::json j = to_json(d);
    EXPECT_DOUBLE_EQ(j["gain"].get<double>(), d.heldout_rms_before / d.heldout_rms_after);
    EXPECT_EQ(j["causes"][0]["effect"], "offset");
    EXPECT_EQ(j["rms_unit"], "m");
    EXPECT_FALSE(j.contains("report"));
}

TEST(DiagnosisDriver, NamesNothingInNoise) {
    for (uint32_t seed = 1; seed <= 20; ++seed) {
        ConstantDomain domain(record(0.0, seed));
        const Diagnosis d = run_diagnosis(domain, DiagnoseOptions{});
        EXPECT_TRUE(d.causes.empty()) << "seed " << seed << ": " << to_json(d).dump();
        EXPECT_EQ(d.extended_config["constant"], 0.0);
        EXPECT_DOUBLE_EQ(d.heldout_rms_after, d.heldout_rms_before);
    }
}
