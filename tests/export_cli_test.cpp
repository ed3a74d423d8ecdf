// `bfree param` export flags: textured OBJ+MTL+PNG that round-trips, the layout picture, the
// per-face CSV, glTF files the other subcommands read back; bad paths and options exit with
// the documented code before anything is written.
#include <gtest/gtest.h>
#include <stb/stb_image.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>

#include "app/io/export_input.h"
#include "core/mesh/mesh_io.h"
#include "tests/export_test_util.h"

using namespace bfree;
using namespace bfree::test;
namespace fs = std::filesystem;

namespace {

const std::string kHand = data_path("hand.off") + " --cut " + data_path("hand.cut");

int count_lines(const std::string& text, const std::string& prefix) {
    int n = text.compare(0, prefix.size(), prefix) == 0 ? 1 : 0;
    for (size_t p = 0; (p = text.find("\n" + prefix, p)) != std::string::npos; ++p) ++n;
    return n;
}

struct Png {
    int w = 0, h = 0;
    std::vector<unsigned char> rgb;
};
Png read_png(const std::string& path) {
    Png png;
    int comp = 0;
    unsigned char* p = stbi_load(path.c_str(), &png.w, &png.h, &comp, 3);
    EXPECT_NE(p, nullptr) << path;
    if (p) png.rgb.assign(p, p + size_t(png.w) * png.h * 3);
    stbi_image_free(p);
    return png;
}

// `param` with `extra` fails with `code` and `message`, writes nothing into the test directory.
void expect_param_refused(const std::string& extra, int code, const std::string& message) {
    const std::string d = temp_dir() + "/refused";
    fs::create_directories(d);
    const CliResult r = run_cli("param " + kHand + " " + extra);
    EXPECT_EQ(r.code, code) << extra << ": " << r.err;
    EXPECT_NE(r.err.find(message), std::string::npos) << extra << ": " << r.err;
    EXPECT_TRUE(fs::is_empty(d)) << extra;
}

}  // namespace

// A degenerate face has no qc and no area ratio: its CSV cells are empty, not 0 (lion's circle
// stage has 12 such faces); the texture-size floor takes the default checkers with it.
TEST(ExportCli, FaceCsvLeavesDegenerateFacesEmptyAndSmallTexturesWork) {
    const std::string d = temp_dir();
    const CliResult r = run_cli("param " + data_path("lion.off") + " --faces-csv " + d + "/f.csv -o " + d +
                                "/l.glb --texture-size 8");
    ASSERT_EQ(r.code, 0) << r.err;
    std::istringstream csv(read_text(d + "/f.csv"));
    std::string line;
    int degenerate = 0;
    while (std::getline(csv, line)) {
        if (line.size() < 2 || line.substr(line.size() - 2) != ",1") continue;  // degenerate = 1
        ++degenerate;
        std::vector<std::string> cells;
        std::istringstream row(line);
        for (std::string c; std::getline(row, c, ',');) cells.push_back(c);
        ASSERT_EQ(cells.size(), 9u) << line;
        EXPECT_EQ(cells[2], "") << line;  // qc
        EXPECT_EQ(cells[3], "") << line;  // log_area
    }
    EXPECT_GE(degenerate, 12);
}

TEST(ExportCli, ObjMtlPngLayoutAndFaceCsv) {
    const std::string d = temp_dir();
    const CliResult r =
        run_cli("param " + kHand + " -o " + d + "/hand.obj --texture-size 256 --checkers 8 --layout-png " + d +
                "/layout.png --faces-csv " + d + "/faces.csv --bake-heatmap qc");
    ASSERT_EQ(r.code, 0) << r.err;
    const std::string obj = read_text(d + "/hand.obj");
    EXPECT_EQ(count_lines(obj, "v "), 1197);
    EXPECT_EQ(count_lines(obj, "vn "), 1197);
    EXPECT_EQ(count_lines(obj, "f "), 2390);
    EXPECT_GT(count_lines(obj, "vt "), 1197);
    EXPECT_EQ(count_lines(obj, "mtllib hand.mtl"), 1);
    EXPECT_EQ(count_lines(obj, "usemtl bfree_checker"), 1);
    const size_t f0 = obj.find("\nf ") + 1;
    EXPECT_TRUE(std::regex_match(obj.substr(f0, obj.find('\n', f0) - f0), std::regex(R"(f( (\d+)/\d+/\2){3})")))
        << "f v/vt/vn with vn indexed like v: " << obj.substr(f0, 40);
    // --bake-heatmap: a colour after each vertex, in [0,1].
    const size_t v0 = obj.find("\nv ") + 1;
    std::istringstream first_v(obj.substr(v0, obj.find('\n', v0) - v0));
    std::string key;
    std::vector<double> values;
    first_v >> key;
    for (double x; first_v >> x;) values.push_back(x);
    ASSERT_EQ(values.size(), 6u) << "v x y z r g b";
    for (int c = 3; c < 6; ++c) EXPECT_TRUE(values[c] >= 0 && values[c] <= 1) << values[c];
    const std::string mtl = read_text(d + "/hand.mtl");
    EXPECT_NE(mtl.find("newmtl bfree_checker"), std::string::npos);
    EXPECT_NE(mtl.find("\nmap_Kd hand.png\n"), std::string::npos) << mtl;
    const Png tex = read_png(d + "/hand.png");
    EXPECT_EQ(tex.w, 256);
    EXPECT_NE(tex.rgb[0], tex.rgb[3 * 32]);  // the next square along the first row differs
    EXPECT_EQ(tex.rgb[0], tex.rgb[3 * 64]);

    // Round trip: the OBJ reads back to the input's vertices and faces and the map's UVs.
    const MeshFile in = read_mesh(data_path("hand.off"));
    const MeshFile back = read_mesh(d + "/hand.obj");
    const ExportInput expected = hand_export_input();
    ASSERT_EQ(back.mesh.num_vertices(), in.mesh.num_vertices());
    EXPECT_LE((back.mesh.V - in.mesh.V).cwiseAbs().maxCoeff(), 1e-12);
    EXPECT_EQ(back.mesh.F, in.mesh.F);
    // The map moved into the unit square (its longer side [0,1]), as the glTF's TEXCOORD_0.
    ASSERT_EQ(back.UV.rows(), expected.disk.mesh.num_vertices());
    const RowMatrix2d unit = to_unit(expected.maps[0].UV, unit_frame(expected.maps[0].UV));
    EXPECT_LE((back.UV - unit).cwiseAbs().maxCoeff(), 1e-12);
    EXPECT_GE(back.UV.minCoeff(), 0.0);
    EXPECT_LE(back.UV.maxCoeff(), 1.0);
    EXPECT_NEAR(back.UV.maxCoeff(), 1.0, 1e-12);
    EXPECT_EQ(back.FUV, expected.disk.mesh.F);

    const Png layout = read_png(d + "/layout.png");
    EXPECT_EQ(layout.w, 256);
    EXPECT_EQ(layout.h, 256);
    int black = 0, white = 0;
    for (size_t i = 0; i < layout.rgb.size(); i += 3) {
        black += layout.rgb[i] == 0 && layout.rgb[i + 1] == 0 && layout.rgb[i + 2] == 0;
        white += layout.rgb[i] == 255 && layout.rgb[i + 1] == 255 && layout.rgb[i + 2] == 255;
    }
    EXPECT_GT(black, 256) << "boundary drawn";
    EXPECT_GT(white, 256 * 16) << "background around the map";

    const std::string csv = read_text(d + "/faces.csv");
    EXPECT_EQ(csv.substr(0, csv.find('\n')),
              "face,stage,qc,log_area,angle_err_deg_0,angle_err_deg_1,angle_err_deg_2,flipped,degenerate");
    EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1 + 4 * 2390);
    EXPECT_EQ(count_lines(csv, "0,fixed-qh,"), 1);
    EXPECT_EQ(count_lines(csv, "2389,circle,"), 1);
    EXPECT_EQ(csv.find("nan"), std::string::npos);
}

TEST(ExportCli, GltfFilesFeedInfoMetricsAndParam) {
    const std::string d = temp_dir();
    const CliResult r = run_cli("param " + kHand + " -o " + d + "/hand.glb --report " + d + "/r.json");
    ASSERT_EQ(r.code, 0) << r.err;
    const auto report = nlohmann::json::parse(read_text(d + "/r.json"));
    const CliResult m = run_cli("metrics " + d + "/hand.glb --json");
    ASSERT_EQ(m.code, 0) << m.err;
    const auto metrics = nlohmann::json::parse(m.out);
    EXPECT_NEAR(metrics["qc_mean"].get<double>(), report["stages"][3]["metrics"]["qc_mean"].get<double>(), 1e-5);
    EXPECT_EQ(metrics["flipped"], report["stages"][3]["metrics"]["flipped"]);
    const CliResult info = run_cli("info " + d + "/hand.glb --json");
    ASSERT_EQ(info.code, 0) << info.err;
    EXPECT_EQ(nlohmann::json::parse(info.out)["vertices"], 1197);  // seam copies welded again
    // A disk exported as glTF is parameterized again from the glTF.
    ASSERT_EQ(run_cli("param " + data_path("nefertiti.off") + " -o " + d + "/nef.gltf").code, 0);
    const CliResult again = run_cli("param " + d + "/nef.gltf -o " + d + "/nef2.glb");
    EXPECT_EQ(again.code, 0) << again.err;
    expect_valid_gltf(d + "/nef2.glb");
}

TEST(ExportCli, BadOutputsExitBeforeWritingAnything) {
    const std::string d = temp_dir() + "/refused";
    struct Case {
        std::string args;  // D stands for the (empty) output directory
        int code;
        std::string message;
    };
    const std::vector<Case> cases = {
        {"-o D/x.fbx", 2, "x.fbx: unknown output extension '.fbx' (expected .glb, .gltf or .obj)"},
        {"-o D/x", 2, "unknown output extension"},
        {"-o D/no/such/dir/x.glb", 2, "x.glb: folder "},
        {"-o D/no/such/dir/x.gltf", 2, "x.gltf: folder "},
        {"-o D/no/such/dir/x.obj", 2, "x.obj: folder "},
        {"--layout-png D/no/dir/l.png", 2, "l.png: folder "},
        {"--faces-csv D/no/dir/f.csv", 2, "f.csv: folder "},
        {"--layout-png D/l.jpg", 2, "l.jpg: unknown --layout-png extension (expected .png)"},
        {"--faces-csv D/f.txt", 2, "expected .csv"},
        {"-o D/x.glb --texture-size big", 1, "--texture-size takes an integer, got 'big'"},
        {"-o D/x.glb --texture-size 4", 1, "texture size must be 8..8192"},
        {"-o D/x.glb --checkers 0", 1, "checkers must be 1..1024"},
        {"-o D/x.glb --bake-heatmap angle", 1, "--bake-heatmap must be one of qc|area"},
        {"-o D/x.obj --layout-png D/x.png", 2, "x.png: written by both -o and --layout-png; choose another name"},
    };
    for (const Case& c : cases)
        expect_param_refused(std::regex_replace(c.args, std::regex("\\bD/"), d + "/"), c.code, c.message);
    // Unknown extensions are refused before the solve: no table printed.
    const CliResult r = run_cli("param " + kHand + " -o " + d + "/x.png");
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("x.png: unknown output extension '.png' (expected .glb, .gltf or .obj)"), std::string::npos) << r.err;
    EXPECT_EQ(r.out, "");
}
