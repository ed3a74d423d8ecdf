// The bfree command line: bad input gets one clear line naming the file and the problem, the
// documented exit code, and no output file; good input gets the table and the files.
#include <gtest/gtest.h>
#include <fcntl.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <iterator>
#include <array>
#include <cmath>
#include <iomanip>
#include <sstream>

#include <nlohmann/json.hpp>

#include "core/cut/cut_io.h"
#include "core/mesh/shapes.h"
#include "tests/test_util.h"

using namespace bfree;
using namespace bfree::test;
namespace fs = std::filesystem;

namespace {

// Runs `param` on `mesh_path` with -o and expects failure with `code` and `message`.
void expect_param_fails(const std::string& mesh_path, const std::string& extra, int code, const std::string& message) {
    const std::string out = temp_dir() + "/out.obj";
    const CliResult r = run_cli("param " + mesh_path + " " + extra + " -o " + out);
    EXPECT_EQ(r.code, code) << r.err;
    EXPECT_NE(r.err.find(message), std::string::npos) << "stderr: " << r.err;
    EXPECT_NE(r.err.find("bfree: error: "), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(out)) << "partial output written";
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << "one line: " << r.err;
}

Mesh two_pieces() {
    Mesh a = disk(2, 8), b = disk(2, 8);
    Mesh m;
    m.V.resize(a.V.rows() * 2, 3);
    m.V << a.V, (b.V.rowwise() + Eigen::RowVector3d(5, 0, 0));
    m.F.resize(a.F.rows() * 2, 3);
    m.F << a.F, (b.F.array() + int(a.V.rows())).matrix();
    return m;
}

}  // namespace

TEST(Cli, BadFilesExit2AndNameTheFile) {
    const std::string d = temp_dir();
    expect_param_fails(d + "/missing.obj", "", 2, d + "/missing.obj: cannot open");
    expect_param_fails(write_text(d + "/empty.obj", ""), "", 2, "empty.obj: file is empty");
    expect_param_fails(write_text(d + "/mesh.xyz", "v 0 0 0"), "", 2, "unknown mesh extension");
    fs::create_directories(d + "/dir.obj");
    expect_param_fails(d + "/dir.obj", "", 2, "is a directory");
    // Outputs that are directories are named as such before anything is written.
    const CliResult to_dir = run_cli("param " + data_path("hand.off") + " --cut " + data_path("hand.cut") + " -o " + d + "/");
    EXPECT_EQ(to_dir.code, 2);
    EXPECT_NE(to_dir.err.find(d + "/: is a directory; give a file name"), std::string::npos) << to_dir.err;
    fs::create_directories(d + "/c.cut");
    const CliResult cut_to_dir = run_cli("cut " + data_path("hand.off") + " --auto -o " + d + "/c.cut");
    EXPECT_EQ(cut_to_dir.code, 2);
    EXPECT_NE(cut_to_dir.err.find("c.cut: is a directory, not a file to write"), std::string::npos) << cut_to_dir.err;
    expect_param_fails(write_text(d + "/trunc.off", "OFF\n4 2 0\n0 0 0\n1 0 0\n"), "", 2, "file ends after 2 of 4 vertices");
    expect_param_fails(write_text(d + "/garbage.obj", "\x89PNG\r\n\x1a\n\x01\x02 binary junk"), "", 2, "no faces");
    expect_param_fails(write_text(d + "/garbage.off", "OFF\n3 1 0\n0 0 zero\n"), "", 2, "line 3");
    expect_param_fails(write_text(d + "/nan.obj", "v 0 0 0\nv 1 0 nan\nv 0 1 0\nf 1 2 3\n"), "", 2, "NaN or infinite");
    expect_param_fails(write_text(d + "/inf.off", "OFF\n3 1 0\n0 0 0\n1 0 inf\n0 1 0\n3 0 1 2\n"), "", 2, "NaN or infinite");
    expect_param_fails(write_text(d + "/idx.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n"), "", 2,
                       "face references vertex 4 but the file defines 3 vertices before it (line 4)");
    expect_param_fails(write_text(d + "/huge.obj", "v 1e308 0 0\nv -1e308 0 0\nv 0 1e308 0\nf 1 2 3\n"), "", 2,
                       "beyond 1e150");
    // metrics on a map with a NaN texture coordinate: an error, not one more degenerate face.
    const CliResult nan_vt =
        run_cli("metrics " + write_text(d + "/nanvt.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt nan 1\nvt 0 1\nf 1/1 2/2 3/3\n"));
    EXPECT_EQ(nan_vt.code, 2) << nan_vt.out;
    EXPECT_NE(nan_vt.err.find("nanvt.obj: texture coordinate 2 is NaN or infinite"), std::string::npos) << nan_vt.err;
}

// The other checks of inputs and output names: each names the file and the problem.
TEST(Cli, OutputNamesAndMetricsInputsAreChecked) {
    const std::string d = temp_dir();
    const std::string hand = data_path("hand.off");
    struct Case {
        std::string args;
        int code;
        std::string message;
    };
    const std::string uv_face = "vt 0 0\nvt 1 0\nvt 0 1\nf 1/1 2/2 3/3\n";
    const std::vector<Case> cases = {
        {"metrics " + hand, 2, "hand.off: no texture coordinates (OBJ: every face needs f v/vt"},
        {"metrics " + write_text(d + "/nan.obj", "v 0 0 0\nv 1 0 0\nv nan 1 0\n" + uv_face), 2,
         "nan.obj: NaN or infinite vertex coordinates"},
        {"metrics " + write_text(d + "/far.obj", "v 0 0 0\nv 1 0 0\nv 1e200 1 0\n" + uv_face), 2,
         "far.obj: vertex coordinates beyond 1e150; rescale the mesh"},
        {"param " + hand + " --stages-dir " + write_text(d + "/afile", "x"), 2,
         "afile: --stages-dir names a file, not a folder"},
        {"param " + hand + " --report " + d + "/r.txt", 2, "r.txt: unknown --report extension (expected .json)"},
        {"param " + hand + " -o " + d + "/" + std::string(300, 'a') + ".obj", 2, "file name longer than 255 characters"},
        {"param " + data_path("3torus.off") + " --auto-cut --landmarks 100000", 1,
         "--landmarks 100000 is more than " + data_path("3torus.off") + "'s 19 vertices"},
    };
    for (const Case& c : cases) {
        const CliResult r = run_cli(c.args);
        EXPECT_EQ(r.code, c.code) << c.args << "\n" << r.err;
        EXPECT_NE(r.err.find(c.message), std::string::npos) << c.args << "\n" << r.err;
        EXPECT_EQ(r.out.find("stage "), std::string::npos) << c.args << ": no table before the error";
    }
    EXPECT_FALSE(fs::exists(d + "/r.txt"));
}

// Counts, names and files that once crashed or hung the CLI (a helper's bad-input sweep).
TEST(Cli, HostileInputFailsCleanly) {
    const std::string d = temp_dir();
    // A count no file can hold: an error after the file's last vertex, not a failed allocation.
    expect_param_fails(write_text(d + "/count.off", "OFF\n1000000000000000000 1 0\n0 0 0\n"), "", 2,
                       "file ends after 1 of 1000000000000000000 vertices");
    // An element without properties carries no data, whatever its count (it had looped 1e12 times).
    expect_param_fails(write_text(d + "/empty.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n"
                                                     "property float y\nproperty float z\nelement face 1000000000000\n"
                                                     "end_header\n0 0 0\n1 0 0\n0 1 0\n"),
                       "", 2, "no faces");
    // A face repeating a corner leaves the other faces' metrics finite.
    const CliResult rep = run_cli("metrics " + write_text(d + "/rep.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nvt 0 0\nvt 1 0\n"
                                                                          "vt 0 1\nvt 1 1\nf 1/1 2/2 3/3\nf 2/2 4/4 3/3\nf 1/1 1/2 3/3\n") +
                                  " --json");
    ASSERT_EQ(rep.code, 0) << rep.err;
    EXPECT_EQ(rep.out.find("null"), std::string::npos) << rep.out;
    EXPECT_EQ(nlohmann::json::parse(rep.out)["degenerate"], 1);
    const CliResult flat = run_cli("metrics " + write_text(d + "/flat.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 0 0\nvt 0 0\nf 1/1 2/2 3/3\n"));
    EXPECT_EQ(flat.code, 2);
    EXPECT_NE(flat.err.find("every face is degenerate"), std::string::npos) << flat.err;
    // A file name that is not UTF-8 goes into the report (as U+FFFD), not into an abort.
    const std::string odd = d + "/\xff.off";
    fs::copy_file(data_path("head.off"), odd);
    const CliResult named = run_cli("param '" + odd + "' --final circle --report " + d + "/odd.json");
    EXPECT_EQ(named.code, 0) << named.err;
    EXPECT_TRUE(nlohmann::json::accept(read_text(d + "/odd.json")));
    for (const auto& entry : fs::directory_iterator(d))  // and no temporary file left
        EXPECT_EQ(entry.path().filename().string().find(".tmp-"), std::string::npos) << entry.path();
    // Empty and repeated arguments are usage errors, devices are no cut files.
    for (const std::string& bad : {"param '' -o " + d + "/x.obj", "param " + data_path("head.off") + " --cut ''",
                                  "param " + data_path("head.off") + " -o " + d + "/a.obj -o " + d + "/b.obj"}) {
        const CliResult r = run_cli(bad);
        EXPECT_EQ(r.code, 1) << bad << "\n" << r.err;
    }
    expect_param_fails(data_path("head.off"), "--cut /dev/zero", 2, "/dev/zero: is a device, not a cut file");
    // glTF's 32-bit positions cannot hold a mesh 1e100 across: refused, where inf had been written.
    Mesh big = disk(3, 12);
    big.V *= 1e100;
    const std::string glb = d + "/big.glb";
    const CliResult r = run_cli("param " + write_obj(d + "/big.obj", big) + " -o " + glb);
    EXPECT_EQ(r.code, 2) << r.err;
    EXPECT_NE(r.err.find("glTF stores positions as 32-bit floats"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(glb));
}

TEST(Cli, DefectiveMeshesExit2) {
    const std::string d = temp_dir();
    expect_param_fails(write_obj(d + "/fin.obj", finned_grid()), "", 2, "1 non-manifold edge (");
    expect_param_fails(write_text(d + "/bowtie.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv -1 0 0\nv -1 -1 0\nf 1 2 3\nf 1 4 5\n"),
                       "", 2, "1 non-manifold vertex (");
    expect_param_fails(write_text(d + "/dup.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nf 1 2 3\nf 2 4 3\nf 2 3 1\n"), "",
                       2, "1 duplicate face (");
    expect_param_fails(write_text(d + "/zero.obj", "v 0 0 0\nv 1 0 0\nv 2 0 0\nv 1 1 0\nf 1 2 4\nf 2 3 4\nf 1 3 2\n"),
                       "", 2, "1 zero-area face (first: line 7)");
    expect_param_fails(write_text(d + "/flat.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 2 0 0\nf 1 2 3\nf 2 4 3\nf 1 2 2\n"), "",
                       2, "1 zero-area face (");
}

TEST(Cli, WrongTopologyExits3WithAdvice) {
    const std::string d = temp_dir();
    expect_param_fails(write_obj(d + "/ball.obj", icosphere(1)), "", 3, "mesh is closed (genus 0); give a cut");
    expect_param_fails(write_obj(d + "/two.obj", two_pieces()), "", 3, "mesh has 2 separate pieces; bfree maps one connected piece at a time (split the file)");
    expect_param_fails(write_obj(d + "/tube.obj", open_cylinder(3, 12, 1.0)), "", 3, "annulus");
    Mesh holed_torus = torus(12, 8);
    holed_torus.F.conservativeResize(holed_torus.F.rows() - 1, 3);
    expect_param_fails(write_obj(d + "/torus.obj", holed_torus), "", 3, "genus 1");
}

TEST(Cli, BadCutFilesExit2) {
    const std::string d = temp_dir();
    const std::string ball = write_obj(d + "/ball.obj", icosphere(1));
    expect_param_fails(ball, "--cut " + write_text(d + "/range.cut", "0 1\n1 999\n"), 2, "line 2: vertex 999 out of range");
    expect_param_fails(ball, "--cut " + write_text(d + "/nonedge.cut", "# far apart\n0 3\n"), 2, "(0, 3) is not an edge");
    expect_param_fails(ball, "--cut " + write_text(d + "/words.cut", "zero one\n"), 2, "expected an integer");
    expect_param_fails(ball, "--cut " + write_text(d + "/empty.cut", "# nothing\n"), 2, "names no edges");
    expect_param_fails(ball, "--cut " + d + "/missing.cut", 2, "missing.cut: cannot open");
    expect_param_fails(ball, "--cut " + write_text(d + "/bad.selection.txt", "0 1\n\n0 1 2\n"), 2, "odd number");
    // Two disjoint slits open two holes: an annulus, refused with advice.
    const Mesh sphere = icosphere(1);
    int far = 0;  // the face opposite face 0
    for (int f = 0; f < sphere.num_faces(); ++f)
        if (sphere.V.row(sphere.F(f, 0)).dot(sphere.V.row(sphere.F(0, 0))) < sphere.V.row(sphere.F(far, 0)).dot(sphere.V.row(sphere.F(0, 0)))) far = f;
    // Each slit runs along two edges of a face, opening the vertex between them.
    auto slit = [&](int f) {
        const auto v = [&](int k) { return std::to_string(sphere.F(f, k)); };
        return v(0) + " " + v(1) + "\n" + v(1) + " " + v(2) + "\n";
    };
    const std::string slits = slit(0) + slit(far);
    expect_param_fails(ball, "--cut " + write_text(d + "/two_slits.cut", slits), 3, "annulus");
    const std::string one_edge = std::to_string(sphere.F(0, 0)) + " " + std::to_string(sphere.F(0, 1)) + "\n";
    expect_param_fails(ball, "--cut " + write_text(d + "/one_edge.cut", one_edge), 3, "the cut leaves the mesh closed");
}

TEST(Cli, UsageErrorsExit1) {
    EXPECT_EQ(run_cli("").code, 1);
    EXPECT_EQ(run_cli("frobnicate x.obj").code, 1);
    EXPECT_EQ(run_cli("param").code, 1);
    const CliResult r = run_cli("param x.obj --tensor sideways");
    EXPECT_EQ(r.code, 1);
    EXPECT_NE(r.err.find("--tensor must be one of inverse|literal"), std::string::npos);
    EXPECT_EQ(run_cli("param x.obj --final fixed-qh --no-fixed-qh").code, 1);
    EXPECT_EQ(run_cli("param x.obj --bogus").code, 1);
    EXPECT_EQ(run_cli("--help").code, 0);
    const CliResult help = run_cli("param --help");  // after a command too, as users type it
    EXPECT_EQ(help.code, 0);
    EXPECT_NE(help.out.find("usage: bfree"), std::string::npos);
}

TEST(Cli, StagesPastFinalAreWarnedAndNotRun) {
    const CliResult r = run_cli("param " + data_path("pig.off") + " --refine 3 --repair --final free-qh");
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.err.find("bfree: warning: --refine 3 does not run: --final free-qh stops the pipeline there"),
              std::string::npos) << r.err;
    EXPECT_NE(r.err.find("bfree: warning: --repair does not run: --final free-qh"), std::string::npos) << r.err;
    EXPECT_NE(r.out.find("refined           stale"), std::string::npos) << r.out;
    const CliResult quiet = run_cli("param " + data_path("pig.off") + " --refine 3 --final refined");
    EXPECT_EQ(quiet.err.find("does not run"), std::string::npos) << quiet.err;
}

TEST(Cli, ParamWritesObjStagesAndReport) {
    const std::string d = temp_dir();
    const CliResult r = run_cli("param " + data_path("hand.off") + " --cut " + data_path("hand.cut") + " -o " + d +
                                "/out.obj --stages-dir " + d + "/stages --report " + d + "/r.json");
    ASSERT_EQ(r.code, 0) << r.err;
    for (const char* col : {"stage", "seconds", "flipped", "degenerate", "qc_mean", "area_log_abs_mean",
                            "angle_err_mean_deg", "boundary_self_intersections"})
        EXPECT_NE(r.out.find(col), std::string::npos) << col;
    EXPECT_EQ(r.out.find("nan"), std::string::npos);
    for (const char* s : {"circle", "free-conformal", "free-qh", "fixed-qh"}) EXPECT_TRUE(fs::exists(d + "/stages/" + s + ".obj"));
    // The OBJ keeps the input's v lines (1197 vertices) and carries the seam in vt.
    const std::string obj = read_text(d + "/out.obj");
    auto count_prefix = [&](const std::string& prefix) {
        int n = 0;
        for (size_t p = 0; (p = obj.find("\n" + prefix, p)) != std::string::npos; ++p) ++n;
        return n;
    };
    EXPECT_EQ(count_prefix("v "), 1197);
    EXPECT_EQ(count_prefix("f "), 2390);
    EXPECT_GT(count_prefix("vt "), 1197);  // seam vertices appear twice
    const CliResult m = run_cli("metrics " + d + "/out.obj --json");
    ASSERT_EQ(m.code, 0) << m.err;
    const auto report = nlohmann::json::parse(read_text(d + "/r.json"));
    const auto metrics = nlohmann::json::parse(m.out);
    EXPECT_NEAR(metrics["qc_mean"].get<double>(), report["stages"][3]["metrics"]["qc_mean"].get<double>(), 1e-9);
    EXPECT_EQ(metrics["flipped"], report["stages"][3]["metrics"]["flipped"]);
    EXPECT_EQ(report["stages"][3]["name"], "fixed-qh");
    EXPECT_TRUE(report["stages"][0].contains("seconds"));
    EXPECT_TRUE(report.contains("seconds_total"));
    EXPECT_EQ(report["mesh"]["vertices"], 1197);
    // Read again, the written map is cut along its texture seams (the hand is closed: it had
    // needed --cut or --auto-cut), and gives the same stages.
    const CliResult again = run_cli("param " + d + "/out.obj --report " + d + "/again.json");
    ASSERT_EQ(again.code, 0) << again.err;
    const auto j = nlohmann::json::parse(read_text(d + "/again.json"));
    EXPECT_EQ(j["cut"]["edges"], report["cut"]["edges"]);
    EXPECT_EQ(j["cut"]["source"], "its " + std::to_string(report["cut"]["edges"].get<int>()) + " texture seam edges");
    EXPECT_NEAR(j["stages"][3]["metrics"]["qc_mean"].get<double>(), report["stages"][3]["metrics"]["qc_mean"].get<double>(),
                1e-6);
}

TEST(Cli, UnwritableOutputsFailBeforeAnythingIsWritten) {
    const std::string d = temp_dir();
    fs::create_directories(d + "/taken.json");
    const std::string mesh = data_path("nefertiti.off");
    for (const std::string& outputs :
         {"-o " + d + "/missing/x.obj --stages-dir " + d + "/st1 --report " + d + "/r1.json",
          "--report " + d + "/taken.json --stages-dir " + d + "/st2 -o " + d + "/ok.obj"}) {
        const CliResult r = run_cli("param " + mesh + " " + outputs);
        EXPECT_EQ(r.code, 2) << r.err;
    }
    for (const char* left : {"/st1", "/st2", "/r1.json", "/ok.obj", "/ok.mtl", "/ok.png"})
        EXPECT_FALSE(fs::exists(d + left)) << left;
    // --stages-dir writes the same form as -o OUT.obj.
    ASSERT_EQ(run_cli("param " + mesh + " --stages-dir " + d + "/st3 -o " + d + "/o.obj").code, 0);
    const std::string stage = read_text(d + "/st3/fixed-qh.obj"), out = read_text(d + "/o.obj");
    EXPECT_EQ(stage.substr(stage.find("\nf ")), out.substr(out.find("\nf ")));
    EXPECT_TRUE(fs::exists(d + "/st3/fixed-qh.mtl"));
}

// Nothing is lost: an output that names an input (in another spelling too) is refused before
// anything runs, and the inputs stay as they were.
TEST(Cli, OutputsNeverOverwriteTheInput) {
    const std::string d = temp_dir();
    ASSERT_EQ(run_cli("param " + data_path("hand.off") + " --cut " + data_path("hand.cut") + " -o " + d + "/hand.obj").code, 0);
    fs::copy_file(data_path("hand.off"), d + "/hand.off");
    fs::copy_file(data_path("hand.cut"), d + "/cut.json");  // an edge list, whatever its name
    const std::string obj = read_text(d + "/hand.obj"), off = read_text(d + "/hand.off"), cut = read_text(d + "/cut.json");
    for (const std::string& command : {"param " + d + "/hand.obj --cut " + d + "/cut.json -o " + d + "/./hand.obj",
                                       "param " + d + "/hand.off --cut " + d + "/cut.json --report " + d + "/cut.json",
                                       "cut " + d + "/hand.off --auto -o " + d + "/hand.off"}) {
        const CliResult r = run_cli(command);
        EXPECT_EQ(r.code, 2) << command << ": " << r.err;
        EXPECT_TRUE(r.err.find("would overwrite the input") != std::string::npos ||
                    r.err.find("-o names a mesh file") != std::string::npos)
            << r.err;
    }
    EXPECT_EQ(read_text(d + "/hand.obj"), obj);
    EXPECT_EQ(read_text(d + "/hand.off"), off);
    EXPECT_EQ(read_text(d + "/cut.json"), cut);
    // A cut is never written under a mesh's name, glTF's included (an edge list in a .glb).
    for (const char* name : {"/c.glb", "/c.GLTF", "/c.stl"}) {
        const CliResult r = run_cli("cut " + d + "/hand.off --auto -o " + d + name);
        EXPECT_EQ(r.code, 2) << name;
        EXPECT_NE(r.err.find("-o names a mesh file"), std::string::npos) << r.err;
        EXPECT_FALSE(fs::exists(d + name));
    }
}

// A .gltf reads its buffer from beside it: "-o out.gltf" writes out.bin, and had replaced the
// input's buffer of that name (the input then unreadable).
TEST(Cli, OutputsNeverOverwriteAGltfInputsBuffer) {
    const std::string d = temp_dir();
    ASSERT_EQ(run_cli("param " + data_path("nefertiti.off") + " -o " + d + "/src.gltf").code, 0);  // a disk
    fs::rename(d + "/src.bin", d + "/out.bin");
    std::string gltf = read_text(d + "/src.gltf");
    const size_t at = gltf.find("\"src.bin\"");
    ASSERT_NE(at, std::string::npos);
    write_text(d + "/in.gltf", gltf.replace(at, 9, "\"out.bin\""));
    const std::string bin = read_text(d + "/out.bin");
    const CliResult r = run_cli("param " + d + "/in.gltf -o " + d + "/out.gltf");
    EXPECT_EQ(r.code, 2) << r.err;
    EXPECT_NE(r.err.find("would overwrite " + d + "/out.bin, which the input " + d + "/in.gltf reads"), std::string::npos) << r.err;
    EXPECT_EQ(read_text(d + "/out.bin"), bin);
    EXPECT_EQ(run_cli("param " + d + "/in.gltf -o " + d + "/other.gltf").code, 0);
}

// A table or JSON that could not be written is a failed run, not exit 0.
TEST(Cli, FailedWriteToStandardOutputIsAnError) {
    const std::string d = temp_dir();
    for (const std::string& command : {"info " + data_path("nefertiti.off") + " --json", "info " + data_path("nefertiti.off"),
                                       "param " + data_path("nefertiti.off")}) {
        const int status = std::system((std::string(BFREE_CLI) + " " + command + " >/dev/full 2>" + d + "/err").c_str());
        ASSERT_TRUE(WIFEXITED(status)) << command;
        EXPECT_EQ(WEXITSTATUS(status), 2) << command;
        EXPECT_NE(read_text(d + "/err").find("bfree: error: cannot write to standard output"), std::string::npos) << command;
    }
    EXPECT_EQ(WEXITSTATUS(std::system((std::string(BFREE_CLI) + " --help >/dev/full 2>/dev/null").c_str())), 2);
    // Nor does such a run replace the files it was to write (it had, then exited 2).
    write_text(d + "/keep.obj", "KEEP");
    write_text(d + "/keep.cut", "KEEP");
    for (const std::string& command : {"param " + data_path("nefertiti.off") + " -o " + d + "/keep.obj --report " + d + "/r.json",
                                       "cut " + data_path("anchor.off") + " --auto -o " + d + "/keep.cut"}) {
        const int status = std::system((std::string(BFREE_CLI) + " " + command + " >/dev/full 2>/dev/null").c_str());
        EXPECT_EQ(WEXITSTATUS(status), 2) << command;
    }
    EXPECT_EQ(read_text(d + "/keep.obj"), "KEEP");
    EXPECT_EQ(read_text(d + "/keep.cut"), "KEEP");
    EXPECT_FALSE(fs::exists(d + "/r.json") || fs::exists(d + "/keep.mtl"));
    // A closed pipe is the same write error, not a death by SIGPIPE (exit 141, no message).
    // (It starts once `true` has gone, so that nothing reads.)
    const std::string piped = "bash -c '(sleep 0.5; exec " + std::string(BFREE_CLI) + " info " + data_path("nefertiti.off") +
                              " --json 2>" + d + "/err) | true; exit ${PIPESTATUS[0]}'";
    const int status = std::system(piped.c_str());
    ASSERT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), 2);
    EXPECT_NE(read_text(d + "/err").find("the pipe closed"), std::string::npos);
}

// A name near the 255-byte limit is written (its temporary had been name + ".tmp-PID", over
// the limit, and the run failed after the solve).
TEST(Cli, LongOutputNamesAreWritten) {
    const std::string d = temp_dir(), name = d + "/" + std::string(245, 'a');
    const CliResult r = run_cli("param " + data_path("nefertiti.off") + " -o " + name + ".obj");
    EXPECT_EQ(r.code, 0) << r.err;
    EXPECT_TRUE(fs::exists(name + ".obj") && fs::exists(name + ".mtl") && fs::exists(name + ".png"));
    for (const auto& entry : fs::directory_iterator(d)) EXPECT_EQ(entry.path().filename().string().find(".tmp-"), std::string::npos);
}

// OBJ's mtllib splits names at spaces ("mtllib a b.mtl" names two files): the .mtl and .png of
// "a b.obj" are a_b.mtl and a_b.png, and the OBJ names them so.
TEST(Cli, ObjWithSpacesNamesItsMaterialWithout) {
    const std::string d = temp_dir();
    const CliResult r = run_cli("param " + data_path("nefertiti.off") + " -o '" + d + "/a b.obj'");
    EXPECT_EQ(r.code, 0) << r.err;
    EXPECT_NE(read_text(d + "/a b.obj").find("\nmtllib a_b.mtl\n"), std::string::npos);
    EXPECT_NE(read_text(d + "/a_b.mtl").find(" a_b.png\n"), std::string::npos);
    EXPECT_TRUE(fs::exists(d + "/a_b.png"));
    EXPECT_FALSE(fs::exists(d + "/a b.mtl"));
}

TEST(Cli, SingleTriangleIsRefused) {
    const std::string d = temp_dir();
    expect_param_fails(write_text(d + "/t.obj", "v 0 0 0\nv 3 0 0\nv 1 2 0\nf 1 2 3\n"), "", 2,
                       "t.obj: mesh is a single triangle");
}

// 16 holes, 17 loops: the text lists the 10 longest and counts the rest; --json has every one.
TEST(Cli, InfoListsTheLongestLoopsOnly) {
    const std::string path = write_obj(temp_dir() + "/holes16.obj", holed_plane(10, 2, 0.0));
    const CliResult r = run_cli("info " + path);
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.out.find("boundary loops: 17\n    loop 0: 40 vertices, 3D length 4\n"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("    loop 9: 4 vertices"), std::string::npos) << r.out;
    EXPECT_EQ(r.out.find("    loop 10:"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("    ... 7 more, none longer than 0.4 (info --json lists them all)\n"), std::string::npos) << r.out;
    const CliResult j = run_cli("info " + path + " --json");
    EXPECT_EQ(nlohmann::json::parse(j.out)["boundary_loops"].size(), 17u);
}

// The wavy plane with 81 one-quad holes maps validly with them free; cut open, its free stages
// fold (52 faults at fixed-qh), and the note says leaving them free can be better.
TEST(Cli, HolesCutOpenThatFoldAreNamed) {
    const std::string path = write_obj(temp_dir() + "/holes81.obj", holed_plane(20, 2));
    const CliResult free = run_cli("param " + path);
    ASSERT_EQ(free.code, 0) << free.err;
    EXPECT_EQ((free.out + free.err).find("note:"), std::string::npos) << free.out << free.err;
    const CliResult cut = run_cli("param " + path + " --auto-cut --cut-holes");
    ASSERT_EQ(cut.code, 0) << cut.err;
    EXPECT_NE(cut.out.find("faults at fixed-qh with its 81 holes cut open; many small holes can map better left free "
                           "(drop --cut-holes)"),
              std::string::npos)
        << cut.out;
}

TEST(Cli, InfoReportsTopologyAndJson) {
    const CliResult r = run_cli("info " + data_path("pig.off") + " --json");
    ASSERT_EQ(r.code, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["boundary_loops"].size(), 7u);
    EXPECT_EQ(j["genus"], 0);
    EXPECT_EQ(j["euler_characteristic"], -5);
    const CliResult c = run_cli("info " + data_path("hand.off") + " --cut " + data_path("hand.cut"));
    ASSERT_EQ(c.code, 0);
    EXPECT_NE(c.out.find("topology: closed genus 0"), std::string::npos);
    EXPECT_NE(c.out.find("topology: disk"), std::string::npos);
    // Euler's formula gives no genus on a non-manifold surface (two triangles sharing a vertex).
    const std::string bowtie = write_text(temp_dir() + "/bowtie.obj",
                                          "v 0 0 0\nv 1 0 0\nv 1 1 0\nv -1 0 0\nv -1 -1 0\nf 1 2 3\nf 1 4 5\n");
    const CliResult b = run_cli("info " + bowtie);
    EXPECT_NE(b.out.find("genus undefined: not a manifold"), std::string::npos) << b.out;
    const CliResult bj = run_cli("info " + bowtie + " --json");
    EXPECT_TRUE(nlohmann::json::parse(bj.out)["genus"].is_null()) << bj.out;
    // info describes a mesh that param refuses, and says that it would (exit 0 all the same).
    const std::string nan = write_text(temp_dir() + "/nan.off", "OFF\n3 1 0\n0 0 0\nnan 0 0\n0 1 0\n3 0 1 2\n");
    const CliResult n = run_cli("info " + nan);
    EXPECT_EQ(n.code, 0);
    EXPECT_NE(n.out.find("refused by param and the viewer: " + nan + ": 1 vertex has NaN"), std::string::npos) << n.out;
    EXPECT_EQ(nlohmann::json::parse(run_cli("info " + nan + " --json").out)["refused"],
              nan + ": 1 vertex has NaN or infinite coordinates");
    EXPECT_FALSE(nlohmann::json::parse(r.out).contains("refused"));
}

TEST(Cli, EveryMeshRunsWithEveryOption) {
    // Every mesh in tests/data and the default mesh, each option on its own; closed and
    // higher-genus meshes through their cut file or --auto-cut.
    const char* options[] = {"", "--holes fill", "--weights mean-value", "--tensor literal", "--no-fixed-qh",
                             "--final free-conformal"};
    const std::vector<std::pair<std::string, std::string>> meshes = {
        {data_path("nefertiti.off"), ""},
        {data_path("mushroom.off"), ""},
        {data_path("pig.off"), ""},
        {data_path("head.off"), ""},
        {data_path("lion.off"), "--cut " + data_path("lion.selection.txt")},
        {data_path("hand.off"), "--cut " + data_path("hand.cut")},
        {data_path("camel.off"), "--auto-cut"},
        {data_path("3torus.off"), "--auto-cut"},
        {data_path("elephant.off"), "--auto-cut"},
        {asset_path("bunny.off"), "--cut " + asset_path("bunny.cut")}};
    for (const auto& [mesh, cut] : meshes)
        for (const char* opt : options) {
            const CliResult r = run_cli("param " + mesh + " " + cut + " " + opt);
            EXPECT_EQ(r.code, 0) << mesh << " " << opt << ": " << r.err;
            EXPECT_EQ(r.out.find("nan"), std::string::npos) << mesh << " " << opt;
            EXPECT_EQ(r.out.find("inf"), std::string::npos) << mesh << " " << opt;
        }
}

TEST(Cli, DefaultMeshIsFlipFreeInEveryStage) {
    const std::string report = temp_dir() + "/r.json";
    const CliResult r = run_cli("param " + asset_path("bunny.off") + " --cut " + asset_path("bunny.cut") + " --report " + report);
    ASSERT_EQ(r.code, 0) << r.err;
    const auto j = nlohmann::json::parse(read_text(report));
    int done = 0;
    for (const auto& s : j["stages"]) {
        if (s["state"] != "done") continue;
        ++done;
        EXPECT_EQ(s["metrics"]["flipped"], 0) << s["name"];
        EXPECT_EQ(s["metrics"]["boundary_self_intersections"], 0) << s["name"];
    }
    EXPECT_EQ(done, 4);  // the paper's stages; refined and repaired are off by default
}

// The table's fault columns and the report's counts are the same numbers, read two ways; lion's
// circle stage has degenerate faces (12), so the degenerate column is seen non-zero.
TEST(Cli, TableFaultColumnsMatchTheReport) {
    const std::string report = temp_dir() + "/r.json";
    const CliResult r = run_cli("param " + data_path("lion.off") + " --report " + report);
    ASSERT_EQ(r.code, 0) << r.err;
    const auto j = nlohmann::json::parse(read_text(report));
    std::istringstream table(r.out);
    std::string line;
    std::getline(table, line);
    std::istringstream header(line);
    std::vector<std::string> columns{std::istream_iterator<std::string>(header), {}};
    auto column = [&](const std::string& name) {
        return int(std::find(columns.begin(), columns.end(), name) - columns.begin());
    };
    ASSERT_LT(column("degenerate"), int(columns.size()));
    int degenerate = 0, rows = 0;
    while (std::getline(table, line)) {
        std::istringstream in(line);
        std::vector<std::string> cells{std::istream_iterator<std::string>(in), {}};
        if (cells.size() != columns.size()) continue;
        for (const auto& s : j["stages"]) {
            if (s["name"] != cells[0] || s["state"] != "done") continue;
            ++rows;
            EXPECT_EQ(std::stoi(cells[column("flipped")]), s["metrics"]["flipped"]) << cells[0];
            EXPECT_EQ(std::stoi(cells[column("degenerate")]), s["metrics"]["degenerate"]) << cells[0];
            EXPECT_EQ(std::stoi(cells[column("boundary_self_intersections")]), s["metrics"]["boundary_self_intersections"])
                << cells[0];
            degenerate += int(s["metrics"]["degenerate"]);
        }
    }
    EXPECT_EQ(rows, 4);
    EXPECT_GT(degenerate, 0);
}

TEST(CliCut, ThroughAutoAndFormats) {
    const std::string d = temp_dir();
    const std::string ball = write_obj(d + "/ball.obj", icosphere(3));
    CliResult r = run_cli("cut " + ball + " --through 0,100,200/5,7 -o " + d + "/a.paths");
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.out.find("before: closed genus 0"), std::string::npos);
    EXPECT_NE(read_text(d + "/a.paths").find("path 0 100 200"), std::string::npos);
    // A torus: a meridian loop plus a dangling branch; --prune keeps the loop only.
    const std::string ring = write_obj(d + "/torus.obj", torus(16, 8));
    r = run_cli("cut " + ring + " --through 0,1,2,3,4,5,6,7,0/0,8,16 --prune -o " + d + "/pruned.cut");
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(parse_cut_file("p.cut", read_text(d + "/pruned.cut"), 128).edges.rows(), 8);
    r = run_cli("cut " + ball + " --auto -o " + d + "/auto.selection.txt");
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.out.find("after:  disk"), std::string::npos);
    r = run_cli("param " + ball + " --cut " + d + "/auto.selection.txt");
    EXPECT_EQ(r.code, 0) << r.err;
    r = run_cli("param " + ball + " --auto-cut --landmarks 3 -o " + d + "/uv.obj");
    EXPECT_EQ(r.code, 0) << r.err;
    EXPECT_NE(run_cli("info " + ball + " --auto-cut --landmarks 3").out.find("tree of shortest paths joining 3 landmarks"),
              std::string::npos);
    // A picked path, and a selection of landmarks only (joined in order: the paper's cut), open
    // the ball into a disk.
    for (const std::string& cut : {write_text(d + "/one.paths", "path 0 100 200\n"),
                                   write_text(d + "/land.selection.txt", "0 100 200\n\n\n")}) {
        r = run_cli("info " + ball + " --cut " + cut);
        ASSERT_EQ(r.code, 0) << cut << "\n" << r.err;
        const size_t after = r.out.find("after the cut");
        ASSERT_NE(after, std::string::npos) << r.out;
        EXPECT_NE(r.out.find("topology: disk (components 1, Euler characteristic 1", after), std::string::npos) << r.out;
        EXPECT_EQ(run_cli("param " + ball + " --cut " + cut).code, 0) << cut;
    }
    // --cut-holes: pig's 6 holes joined to its outer loop, one loop left.
    r = run_cli("info " + data_path("pig.off") + " --auto-cut --cut-holes");
    EXPECT_NE(r.out.find("joined 6 inner loops to the outer one"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("topology: disk (components 1, Euler characteristic 1"), std::string::npos) << r.out;
    // Where free holes fold, param names the cut that joins them; cut open, pig folds nowhere.
    const std::string report = d + "/pig.json";
    r = run_cli("param " + data_path("pig.off") + " --report " + report);
    const std::string note =
        data_path("pig.off") + ": 222 faults at fixed-qh with 6 holes free; --auto-cut --cut-holes joins them to the outer loop";
    EXPECT_NE(r.out.find("note: " + note), std::string::npos) << r.out;
    EXPECT_EQ(nlohmann::json::parse(read_text(report))["hints"], nlohmann::json::array({note}));
    EXPECT_NE(run_cli("param " + data_path("pig.off") + " --holes fill").out.find("239 faults at fixed-qh with 6 holes filled;"),
              std::string::npos);
    EXPECT_EQ(run_cli("param " + data_path("pig.off") + " --final circle").out.find("holes"), std::string::npos);
    // A cut of one's own: the advice names the cut file, and what replaces it.
    ASSERT_EQ(run_cli("cut " + data_path("pig.off") + " --through 14,27 -o " + d + "/leg.cut").code, 0);
    r = run_cli("param " + data_path("pig.off") + " --cut " + d + "/leg.cut");
    EXPECT_NE(r.out.find("cut by " + d + "/leg.cut: 12 faults at fixed-qh with 5 holes free after the cut; joining each "
                         "to the outer loop in the cut file, or --auto-cut --cut-holes in place of --cut, cuts them open"),
              std::string::npos)
        << r.out;
    r = run_cli("cut " + data_path("pig.off") + " --auto -o " + d + "/none.cut");
    EXPECT_NE(r.err.find("the cut has no edges (disk with 6 holes); --cut-holes joins the holes to the outer loop"),
              std::string::npos)
        << r.err;
    r = run_cli("param " + data_path("pig.off") + " --auto-cut --cut-holes -o " + d + "/pig.glb");
    EXPECT_EQ(r.out.find("holes free"), std::string::npos) << r.out;
    // Its export read again keeps the holes cut: the seams join them (a disk with holes already).
    const CliResult reread = run_cli("param " + d + "/pig.glb --report " + d + "/pig-again.json");
    ASSERT_EQ(reread.code, 0) << reread.err;
    EXPECT_EQ(nlohmann::json::parse(read_text(d + "/pig-again.json"))["cut"]["source"], "its 31 texture seam edges");
    EXPECT_EQ(reread.out.find("holes free"), std::string::npos) << reread.out;
    ASSERT_NE(r.out.find("\nfixed-qh "), std::string::npos) << r.out;
    std::istringstream table(r.out.substr(r.out.find("\nfixed-qh ") + 1));
    std::string stage, seconds, flipped, degenerate;
    table >> stage >> seconds >> flipped >> degenerate;
    EXPECT_EQ(flipped + " " + degenerate, "0 0") << r.out;
    EXPECT_EQ(run_cli("param " + data_path("nefertiti.off")).out.find("holes free"), std::string::npos);
    r = run_cli("info " + ball + " --auto-cut");
    EXPECT_NE(r.out.find("after the cut"), std::string::npos);
    EXPECT_EQ(run_cli("param " + data_path("elephant.off") + " --auto-cut").code, 0);
    EXPECT_EQ(run_cli("param " + write_obj(d + "/tube.obj", open_cylinder(4, 16, 1.0)) + " --auto-cut").code, 0);
}

TEST(CliCut, BadCutsGetClearErrors) {
    const std::string d = temp_dir();
    const std::string ball = write_obj(d + "/ball.obj", icosphere(2));
    CliResult r = run_cli("cut " + ball + " --through 0,99999 -o " + d + "/x.cut");
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("vertex 99999 out of range"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(d + "/x.cut"));
    r = run_cli("cut " + write_obj(d + "/two.obj", two_pieces()) + " --through 0,20 -o " + d + "/y.cut");
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("no path from vertex 0 to vertex 20 (different components)"), std::string::npos) << r.err;
    EXPECT_EQ(run_cli("cut " + ball + " --through 0 -o " + d + "/z.cut").code, 1);
    // A slit inside a disk is written, with a warning that names the file.
    const std::string grid_path = write_obj(d + "/grid.obj", grid(10, 10));  // 11 x 11 vertices
    r = run_cli("cut " + grid_path + " --through 36,38,60 -o " + d + "/slit.cut");
    EXPECT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.err.find("bfree: warning: " + grid_path + ": cut does not touch the boundary"), std::string::npos) << r.err;
    // A disk needs no cut: no file that param would refuse ("cut file names no edges").
    r = run_cli("cut " + data_path("nefertiti.off") + " --auto -o " + d + "/none.cut");
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("nefertiti.off: a disk already: it needs no cut (param maps it without --cut); nothing written"),
              std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(d + "/none.cut"));
    EXPECT_EQ(run_cli("param " + ball + " --auto-cut --cut foo.cut").code, 1);
    expect_param_fails(write_obj(d + "/torus.obj", torus(16, 8)), "--cut " + write_text(d + "/m.cut", "0 1\n1 2\n2 3\n3 4\n4 5\n5 6\n6 7\n7 0\n"), 3,
                       "annulus");
    expect_param_fails(ball, "--cut " + write_text(d + "/p.paths", "path 0 99999\n"), 2, "out of range");
    expect_param_fails(ball, "--cut " + write_text(d + "/q.paths", "nonsense\n"), 2, "expected 'path v0 v1 ...'");
    expect_param_fails(write_obj(d + "/torus2.obj", torus(16, 8)), "", 3, "closed (genus 1)");
}

TEST(Cli, RefineRepairAndSpacingRoundTrip) {
    const std::string d = temp_dir();
    const CliResult r = run_cli("param " + data_path("head.off") +
                                " --spacing sqrt-length --refine 3 --refine-from free-qh --refine-tol 1e-4 --repair -o " +
                                d + "/out.obj --stages-dir " + d + "/stages --report " + d + "/r.json");
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.out.find("(repaired)"), std::string::npos) << r.out;  // -o takes the last stage
    for (const char* s : {"refined", "repaired"}) EXPECT_TRUE(fs::exists(d + "/stages/" + s + ".obj")) << s;
    const auto j = nlohmann::json::parse(read_text(d + "/r.json"));
    EXPECT_EQ(j["options"]["spacing"], "sqrt-length");
    EXPECT_EQ(j["options"]["refine"]["iterations"], 3);
    EXPECT_EQ(j["options"]["refine"]["from"], "free-qh");
    EXPECT_DOUBLE_EQ(j["options"]["refine"]["tolerance"].get<double>(), 1e-4);
    EXPECT_EQ(j["options"]["repair"]["from"], "refined");
    EXPECT_EQ(j["options"]["final"], "repaired");
    EXPECT_EQ(j["stages"][4]["name"], "refined");
    EXPECT_EQ(j["stages"][4]["state"], "done");
    EXPECT_EQ(j["stages"][5]["name"], "repaired");
    EXPECT_EQ(j["stages"][5]["metrics"]["flipped"], 0);
    EXPECT_EQ(j["stages"][5]["metrics"]["boundary_self_intersections"], 0);
    EXPECT_TRUE(j["stages"][5]["values"].contains("unflipped_qc_mean_after"));
    // The OBJ written is the repaired map: its metrics equal the report's.
    const CliResult m = run_cli("metrics " + d + "/out.obj --json");
    ASSERT_EQ(m.code, 0) << m.err;
    const auto metrics = nlohmann::json::parse(m.out);
    EXPECT_NEAR(metrics["qc_mean"].get<double>(), j["stages"][5]["metrics"]["qc_mean"].get<double>(), 1e-9);
    EXPECT_EQ(metrics["flipped"], 0);

    const CliResult plain = run_cli("param " + data_path("head.off") + " --repair --repair-from fixed-qh --no-polish --whole-chart input --report " +
                                    d + "/r2.json");
    ASSERT_EQ(plain.code, 0) << plain.err;
    const auto j2 = nlohmann::json::parse(read_text(d + "/r2.json"));
    EXPECT_EQ(j2["options"]["repair"]["from"], "fixed-qh");
    EXPECT_EQ(j2["options"]["repair"]["polish"], false);
    EXPECT_EQ(j["options"]["repair"]["polish"], true);
    EXPECT_EQ(j2["options"]["repair"]["whole_chart"], "input");
    EXPECT_EQ(j["options"]["repair"]["whole_chart"], "settled");
    EXPECT_EQ(j2["options"]["spacing"], "arc-length");
    EXPECT_EQ(j2["stages"][4]["state"], "skipped");
    EXPECT_GT(j2["stages"][3]["metrics"]["flipped"].get<int>(), 0);  // head's free holes collapse...
    EXPECT_EQ(j2["stages"][5]["metrics"]["flipped"], 0);              // ...and the repair opens them
}

// A repair that fell short still writes its map (exit 0) but says so on stderr and in the report
// (femur's fixed-qh, asked for by name: SCAF starts squeezed to det J 1e-21 and leaves 1 of its
// 160 faults, and the faces that needed no repair more distorted: two warnings; README "Valid
// layouts"). By default the repair then takes an earlier stage's map, and the report names it.
TEST(Cli, RepairShortfallIsAWarning) {
    const std::string d = temp_dir();
    const CliResult fallback = run_cli("param " + data_path("femur.off") + " --auto-cut --repair -o " + d +
                                       "/g.obj --report " + d + "/g.json");
    ASSERT_EQ(fallback.code, 0) << fallback.err;
    EXPECT_NE(fallback.err.find("repaired: from free-conformal's map instead"), std::string::npos) << fallback.err;
    const auto g = nlohmann::json::parse(read_text(d + "/g.json"));
    EXPECT_EQ(g["stages"][5]["from"], "free-conformal");
    EXPECT_EQ(g["options"]["repair"]["from"], "fixed-qh");
    EXPECT_EQ(g["options"]["repair"]["fallback"], true);
    EXPECT_EQ(g["stages"][5]["metrics"]["flipped"], 0);
    const CliResult r = run_cli("param " + data_path("femur.off") + " --auto-cut --repair --repair-from fixed-qh -o " +
                                d + "/f.obj --report " + d + "/f.json");
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.err.find("bfree: warning: " + data_path("femur.off") + ": repaired: repair incomplete: "),
              std::string::npos)
        << r.err;
    const auto j = nlohmann::json::parse(read_text(d + "/f.json"));
    EXPECT_EQ(j["options"]["repair"]["fallback"], false);  // named: kept, faults and all
    EXPECT_EQ(j["stages"][5]["from"], "fixed-qh");
    std::string warnings;
    for (const auto& diag : j["stages"][5]["diagnostics"])
        if (diag["kind"] == "warning") warnings += diag["message"].get<std::string>() + "\n";
    EXPECT_NE(warnings.find("repair incomplete: 1 faults remain"), std::string::npos) << warnings;
    EXPECT_NE(warnings.find("more distorted"), std::string::npos) << warnings;
    const CliResult clean = run_cli("param " + data_path("head.off") + " --repair -o " + d + "/h.obj");
    ASSERT_EQ(clean.code, 0) << clean.err;
    EXPECT_EQ(clean.err.find("warning"), std::string::npos) << clean.err;
}

// An option that takes a value, followed by another option, must name itself: taking "-o" as
// the stage would leave the output path as a second MESH and a misleading message.
TEST(Cli, MissingValueBeforeAnotherOptionIsNamed) {
    const CliResult r = run_cli("param " + data_path("pig.off") + " --repair --repair-from -o " +
                                temp_dir() + "/x.obj");
    EXPECT_EQ(r.code, 1);
    EXPECT_NE(r.err.find("--repair-from needs a value, but '-o' follows it"), std::string::npos) << r.err;
}

TEST(Cli, BeyondPaperUsageErrorsExit1) {
    const std::string mesh = data_path("head.off");
    for (const char* bad : {"--refine 0", "--refine x", "--refine 2 --refine-tol -1", "--refine 2 --refine-tol nan",
                            "--refine 2 --refine-from circle", "--refine-from free-qh", "--repair --repair-from repaired", "--no-polish",
                            "--repair-from fixed-qh", "--repair --repair-from refined", "--final repaired",
                            "--final refined", "--spacing bogus", "--whole-chart input", "--repair --whole-chart bogus", "--repair --no-fixed-qh --repair-from fixed-qh"}) {
        const CliResult r = run_cli("param " + mesh + " " + bad);
        EXPECT_EQ(r.code, 1) << bad << "\n" << r.err;
        EXPECT_FALSE(r.err.empty()) << bad;
    }
}

// An output that is a link is written through it (the link stays); a device or FIFO is
// written in place, not replaced by a regular file (a rename had made /dev/null one).
TEST(Cli, OutputsThroughLinksAndIntoDevices) {
    const std::string d = temp_dir();
    write_text(d + "/real.cut", "old");
    fs::create_symlink(d + "/real.cut", d + "/link.cut");
    ASSERT_EQ(run_cli("cut " + data_path("anchor.off") + " --auto -o " + d + "/link.cut").code, 0);
    EXPECT_TRUE(fs::is_symlink(d + "/link.cut"));
    EXPECT_NE(read_text(d + "/real.cut").find("bfree cut of"), std::string::npos);
    ASSERT_EQ(::mkfifo((d + "/fifo.cut").c_str(), 0644), 0);
    // Something must read the FIFO, or the writer waits: this test holds it open for reading
    // (a background `cat`, when it had not opened it in time, waited forever and held ctest's
    // output open), and reads what came once the run is over (the cut file fits the pipe's buffer).
    const int reader = ::open((d + "/fifo.cut").c_str(), O_RDONLY | O_NONBLOCK);
    ASSERT_GE(reader, 0);
    ASSERT_EQ(run_cli("cut " + data_path("anchor.off") + " --auto -o " + d + "/fifo.cut").code, 0);
    EXPECT_EQ(fs::status(d + "/fifo.cut").type(), fs::file_type::fifo);
    std::string from_fifo(65536, '\0');
    const ssize_t got = ::read(reader, from_fifo.data(), from_fifo.size());
    ::close(reader);
    from_fifo.resize(size_t(std::max<ssize_t>(got, 0)));
    EXPECT_NE(from_fifo.find("bfree cut of"), std::string::npos);
    // A FIFO no process reads is refused, where the run had waited for a reader forever.
    const int fifo_run = std::system(("timeout 30 " + std::string(BFREE_CLI) + " cut " + data_path("anchor.off") +
                                      " --auto -o " + d + "/fifo.cut > /dev/null 2> " + d + "/err").c_str());
    EXPECT_EQ(WEXITSTATUS(fifo_run), 2);
    EXPECT_NE(read_text(d + "/err").find("a FIFO no process reads"), std::string::npos) << read_text(d + "/err");
    // A link to /dev/stdout is written in place: the log stdout goes to keeps the table and gets
    // the report after it (renamed onto, the log had been replaced).
    fs::create_symlink("/dev/stdout", d + "/stdout.json");
    write_text(d + "/log.txt", "earlier lines\n");
    ASSERT_EQ(std::system((std::string(BFREE_CLI) + " param " + data_path("nefertiti.off") + " --report " + d +
                           "/stdout.json >> " + d + "/log.txt").c_str()), 0);
    const std::string log = read_text(d + "/log.txt");
    EXPECT_EQ(log.rfind("earlier lines\n", 0), 0u);
    EXPECT_NE(log.find("fixed-qh"), std::string::npos);
    EXPECT_NE(log.find("\"stages\""), std::string::npos);
    EXPECT_TRUE(fs::is_symlink(d + "/stdout.json"));
    // Two outputs that are one file through a link are refused, as two under one name are.
    fs::create_symlink(d + "/out.png", d + "/lp.png");
    const CliResult same = run_cli("param " + data_path("nefertiti.off") + " -o " + d + "/out.obj --layout-png " + d + "/lp.png");
    EXPECT_EQ(same.code, 2);
    EXPECT_NE(same.err.find("written by both"), std::string::npos) << same.err;
    // A null device of its own (where mknod is allowed), so that a failure breaks no one's /dev/null.
    if (::mknod((d + "/null").c_str(), S_IFCHR | 0666, makedev(1, 3)) == 0) {
        ASSERT_EQ(run_cli("cut " + data_path("anchor.off") + " --auto -o " + d + "/null").code, 0);
        EXPECT_EQ(fs::status(d + "/null").type(), fs::file_type::character);
    }
}
