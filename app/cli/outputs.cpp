#include "app/cli/outputs.h"

#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <vector>

#include "app/io/export_file.h"
#include "app/io/gltf_import.h"
#include "app/io/face_csv.h"
#include "app/io/file_set.h"
#include "app/io/layout_png.h"
#include "app/io/report.h"
#include "core/error.h"
#include "core/mesh/mesh_io.h"

namespace bfree::cli {

namespace {

int int_option(const Args& args, const std::string& name, int fallback) {
    if (!args.has(name)) return fallback;
    const std::string text = args.get(name);
    size_t used = 0;
    int value = 0;
    try {
        value = std::stoi(text, &used);
    } catch (const std::exception&) {
        used = 0;
    }
    if (used == 0 || used != text.size()) throw UsageError(name + " takes an integer, got '" + text + "'");
    return value;
}

void require_suffix(const Args& args, const std::string& name, const std::string& ext) {
    if (args.has(name) && lower_extension(args.get(name)) != ext)
        throw IoError(args.get(name) + ": unknown " + name + " extension (expected " + ext + ")");
}

struct Output {
    std::string option, path;
};

// Every file this run will write, with the option that asks for it.
std::vector<Output> planned_outputs(const Args& args) {
    std::vector<Output> outputs;
    if (args.has("--stages-dir"))
        for (int k = 0; k < kNumStages; ++k)
            for (const std::string& p : export_file_paths(stage_file(args.get("--stages-dir"), Stage(k))))
                outputs.push_back({"--stages-dir", p});
    if (args.has("-o"))
        for (const std::string& p : export_file_paths(args.get("-o"))) outputs.push_back({"-o", p});
    for (const char* option : {"--layout-png", "--faces-csv", "--report"})
        if (args.has(option)) outputs.push_back({option, args.get(option)});
    return outputs;
}

// Where `path` leads through its links, also to a file that does not exist yet.
std::filesystem::path resolved(const std::string& path) {
    namespace fs = std::filesystem;
    std::error_code ec;
    fs::path p = fs::absolute(path, ec);
    for (int hops = 0; hops < 40 && fs::is_symlink(fs::symlink_status(p, ec)); ++hops) {
        const fs::path next = fs::read_symlink(p, ec);
        if (ec) break;
        p = next.is_absolute() ? next : p.parent_path() / next;
    }
    const fs::path canonical = fs::weakly_canonical(p, ec);
    return ec ? p.lexically_normal() : canonical;  // (a name over 255 bytes fails here: as written)
}

// The same file, through links too (one to a file not written yet included), or the same path.
bool same_file(const std::string& a, const std::string& b) {
    namespace fs = std::filesystem;
    std::error_code ec;
    return fs::exists(a, ec) && fs::exists(b, ec) ? fs::equivalent(a, b, ec) : resolved(a) == resolved(b);
}

// Two outputs under one name, or one a link to the other, would silently overwrite each other
// (-o x.obj writes x.png; --layout-png lp.png with lp.png -> x.png had replaced the texture).
void require_distinct_outputs(const std::vector<Output>& outputs) {
    for (size_t i = 0; i < outputs.size(); ++i)
        for (size_t j = i + 1; j < outputs.size(); ++j)
            if (same_file(outputs[i].path, outputs[j].path))
                throw IoError(outputs[j].path + ": written by both " + outputs[i].option + " and " + outputs[j].option +
                              "; choose another name");
}

// Fails now, before the solve and before any file is written, when an output cannot be
// written: its folder is missing or not writable, or the name is taken by a folder.
void require_writable(const std::vector<Output>& outputs, const std::string& stages_dir) {
    namespace fs = std::filesystem;
    std::error_code ec;
    if (!stages_dir.empty() && fs::exists(stages_dir, ec) && !fs::is_directory(stages_dir, ec))
        throw IoError(stages_dir + ": --stages-dir names a file, not a folder");
    for (const Output& o : outputs) {
        if (fs::is_directory(o.path, ec)) throw IoError(o.path + ": is a folder; give a file name");
        fs::path folder = fs::path(o.path).parent_path();
        if (folder.empty()) folder = ".";
        if (o.option == "--stages-dir" && !fs::exists(folder, ec)) folder = folder.parent_path().empty() ? "." : folder.parent_path();
        if (!fs::is_directory(folder, ec)) throw IoError(o.path + ": folder " + folder.string() + " does not exist");
        const fs::path probe = folder / (".bfree-write-test-" + std::to_string(::getpid()));
        { std::ofstream test(probe); if (!test) throw IoError(o.path + ": cannot write in " + folder.string() + ": " + std::strerror(errno)); }
        fs::remove(probe, ec);
        if (file_name_of(o.path).size() > 255) throw IoError(o.path + ": file name longer than 255 characters");
    }
}


}  // namespace

void require_not_input(const std::vector<std::pair<std::string, std::string>>& outputs, const std::vector<std::string>& inputs) {
    for (const std::string& input : inputs) {
        for (const auto& [output, option] : outputs)
            if (same_file(output, input))
                throw IoError(output + ": " + option + " would overwrite the input " + input + "; choose another name");
        for (const std::string& f : gltf_external_files(input))  // read once: "-o out.gltf" writes out.bin
            for (const auto& [output, option] : outputs)
                if (same_file(output, f))
                    throw IoError(output + ": " + option + " would overwrite " + f + ", which the input " + input +
                                  " reads; choose another name");
    }
}

ExportOptions export_options_from(const Args& args) {
    ExportOptions o;
    o.texture_size = int_option(args, "--texture-size", o.texture_size);
    // The default 16 squares shrink with a texture under 16 pixels (--texture-size 8 had failed on it).
    o.checkers = int_option(args, "--checkers", std::min(o.checkers, o.texture_size));
    o.all_stages_uv = args.has("--all-stages-uv");
    if (args.has("--bake-heatmap")) o.heatmap = *heatmap_from_name(args.choice("--bake-heatmap", {"qc", "area"}));
    try {
        check_export_options(o);
    } catch (const InvalidInputError& e) {
        throw UsageError(e.what());
    }
    return o;
}

// Options that change nothing in this run: said, so that a user does not look for their effect.
void warn_unused_export_options(const Args& args) {
    auto warn = [](const std::string& text) { std::cerr << "bfree: warning: " << text << "\n"; };
    const bool textured = args.has("-o") || args.has("--stages-dir");
    for (const char* option : {"--texture-size", "--checkers", "--bake-heatmap", "--all-stages-uv"})
        if (args.has(option) && !textured && !(args.has("--layout-png") && std::string(option) != "--all-stages-uv"))
            warn(std::string(option) + " has no effect without -o or --stages-dir");
    if (args.has("--all-stages-uv") && args.has("-o") && !args.has("--stages-dir") &&
        export_format_of(args.get("-o")) == ExportFormat::Obj)
        warn("--all-stages-uv has no effect on an .obj (one vt set); it adds TEXCOORD_n to .glb/.gltf");
}

void check_export_args(const Args& args) {
    export_options_from(args);
    warn_unused_export_options(args);
    if (args.has("-o")) export_format_of(args.get("-o"));
    require_suffix(args, "--layout-png", ".png");
    require_suffix(args, "--faces-csv", ".csv");
    if (args.has("--report") && lower_extension(args.get("--report")) != ".json")
        throw IoError(args.get("--report") + ": unknown --report extension (expected .json)");
    const std::vector<Output> outputs = planned_outputs(args);
    require_distinct_outputs(outputs);
    std::vector<std::string> inputs = args.positional;
    if (args.has("--cut")) inputs.push_back(args.get("--cut"));
    std::vector<std::pair<std::string, std::string>> written;
    for (const Output& o : outputs) written.emplace_back(o.path, o.option);
    require_not_input(written, inputs);
    require_writable(outputs, args.get("--stages-dir"));
}

std::string stage_file(const std::string& dir, Stage stage) { return dir + "/" + stage_name(stage) + ".obj"; }

void write_exports(const Args& args, const Input& in, const Pipeline& pipeline, Stage final_stage) {
    nlohmann::json options = to_json(pipeline.params());
    options["final"] = stage_name(final_stage);
    if (in.has_cut) options["cut"] = in.cut_source;
    const ExportOptions o = export_options_from(args);
    if (args.has("--stages-dir")) {
        const std::string dir = args.get("--stages-dir");
        std::error_code ec;
        std::filesystem::create_directories(dir, ec);
        if (ec) throw IoError(dir + ": cannot create folder: " + ec.message());
        int written = 0;
        for (int k = 0; k < kNumStages; ++k)
            if (pipeline.done(Stage(k))) {
                export_file(export_input(in.file.mesh, in.disk, pipeline, Stage(k), options, in.path), o,
                            stage_file(dir, Stage(k)));
                ++written;
            }
        std::cout << "wrote " << dir << "/ (" << written << " stages, <stage>.obj each)\n";
    }
    if (!args.has("-o") && !args.has("--layout-png") && !args.has("--faces-csv")) return;
    const ExportInput input = export_input(in.file.mesh, in.disk, pipeline, final_stage, options, in.path);
    if (args.has("-o")) {
        export_file(input, o, args.get("-o"));
        std::cout << "wrote " << args.get("-o") << " (" << stage_name(final_stage) << ")\n";
        const std::string note = export_precision_note(input, args.get("-o"));
        if (!note.empty()) std::cerr << "bfree: warning: " << args.get("-o") << ": " << note << "\n";
    }
    if (args.has("--layout-png")) {
        export_layout_png(input, o, args.get("--layout-png"));
        std::cout << "wrote " << args.get("--layout-png") << " (layout of " << stage_name(final_stage) << ")\n";
    }
    if (args.has("--faces-csv")) {
        export_face_csv(input, args.get("--faces-csv"));
        std::cout << "wrote " << args.get("--faces-csv") << " (" << input.maps.size() << " stages)\n";
    }
}

}  // namespace bfree::cli
