// Real meshes from Debian's libcgal-demo (tests/data, see tests/data/README.md): the per-stage
// METRICS.md summary of `bfree param` must match the golden JSON in tests/golden.
// Regenerate after a deliberate change with BFREE_UPDATE_GOLDEN=1 and explain it in the commit.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>

#include "tests/test_util.h"

using namespace bfree::test;
using nlohmann::json;

namespace {

struct GoldenCase {
    const char* name;
    const char* mesh;
    const char* options;
};

const GoldenCase kCases[] = {
    {"nefertiti", "nefertiti.off", ""},
    {"nefertiti_mean_value", "nefertiti.off", "--weights mean-value"},
    {"nefertiti_literal", "nefertiti.off", "--tensor literal"},
    {"mushroom", "mushroom.off", ""},
    {"pig", "pig.off", ""},
    {"pig_fill", "pig.off", "--holes fill"},
    {"head", "head.off", ""},
    {"head_fill", "head.off", "--holes fill"},
    {"hand_cut", "hand.off", "--cut DATA/hand.cut"},
};

std::string with_data(std::string options) {
    const std::string key = "DATA/";
    for (size_t p; (p = options.find(key)) != std::string::npos;) options.replace(p, key.size(), data_path(""));
    return options;
}

json stage_metrics(const json& report) {
    json out = json::object();
    for (const auto& s : report["stages"])
        if (s.contains("metrics")) out[s["name"].get<std::string>()] = s["metrics"];  // skipped stages have none
    return out;
}

class Golden : public ::testing::TestWithParam<GoldenCase> {};

}  // namespace

TEST_P(Golden, StageMetricsMatch) {
    const GoldenCase& c = GetParam();
    const std::string report = temp_dir() + "/report.json";
    const CliResult r = run_cli("param " + data_path(c.mesh) + " " + with_data(c.options) + " --report " + report);
    ASSERT_EQ(r.code, 0) << r.err;
    std::ifstream in(report);
    const json got = stage_metrics(json::parse(in));
    const std::string golden_path = std::string(BFREE_SOURCE_DIR) + "/tests/golden/" + c.name + ".json";
    if (std::getenv("BFREE_UPDATE_GOLDEN")) {
        std::ofstream(golden_path) << got.dump(2) << "\n";
        GTEST_SKIP() << "golden written";
    }
    std::ifstream golden_in(golden_path);
    ASSERT_TRUE(golden_in) << "missing " << golden_path;
    const json want = json::parse(golden_in);
    for (const auto& [stage, metrics] : want.items()) {
        ASSERT_TRUE(got.contains(stage)) << stage;
        for (const auto& [key, value] : metrics.items()) {
            const double w = value.get<double>(), g = got[stage][key].get<double>();
            EXPECT_NEAR(g, w, 1e-6 * std::abs(w) + 1e-9) << c.name << " " << stage << " " << key;
        }
    }
}

INSTANTIATE_TEST_SUITE_P(RealMeshes, Golden, ::testing::ValuesIn(kCases),
                         [](const auto& info) { return std::string(info.param.name); });
