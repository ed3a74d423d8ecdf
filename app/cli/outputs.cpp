#include "app/cli/outputs.h"

#include <filesystem>
#include <iostream>
#include <vector>

#include "app/io/export_file.h"
#include "app/io/face_csv.h"
#include "app/io/file_set.h"
#include "app/io/layout_png.h"
#include "app/io/report.h"
#include "core/error.h"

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
    if (args.has(name) && lower_extension_of(args.get(name)) != ext)
        throw IoError(args.get(name) + ": unknown " + name + " extension (expected " + ext + ")");
}

// Two outputs under one name would silently overwrite each other (-o x.obj writes x.png).
void require_distinct_outputs(const Args& args) {
    struct Output {
        std::string normal, option, path;
    };
    std::vector<Output> outputs;
    auto add = [&](const std::string& path, const std::string& option) {
        outputs.push_back({std::filesystem::absolute(path).lexically_normal().string(), option, path});
    };
    if (args.has("-o"))
        for (const std::string& p : export_file_paths(args.get("-o"))) add(p, "-o");
    for (const char* option : {"--layout-png", "--faces-csv", "--report"})
        if (args.has(option)) add(args.get(option), option);
    for (size_t i = 0; i < outputs.size(); ++i)
        for (size_t j = i + 1; j < outputs.size(); ++j)
            if (outputs[i].normal == outputs[j].normal)
                throw IoError(outputs[j].path + ": written by both " + outputs[i].option + " and " + outputs[j].option +
                              "; choose another name");
}

}  // namespace

ExportOptions export_options_from(const Args& args) {
    ExportOptions o;
    o.texture_size = int_option(args, "--texture-size", o.texture_size);
    o.checkers = int_option(args, "--checkers", o.checkers);
    o.all_stages_uv = args.has("--all-stages-uv");
    if (args.has("--bake-heatmap")) o.heatmap = *heatmap_from_name(args.choice("--bake-heatmap", {"qc", "area"}));
    try {
        check_export_options(o);
    } catch (const InvalidInputError& e) {
        throw UsageError(e.what());
    }
    return o;
}

void check_export_args(const Args& args) {
    export_options_from(args);
    if (args.has("-o")) export_format_of(args.get("-o"));
    require_suffix(args, "--layout-png", ".png");
    require_suffix(args, "--faces-csv", ".csv");
    require_distinct_outputs(args);
}

void write_exports(const Args& args, const Input& in, const Pipeline& pipeline, Stage final_stage) {
    if (!args.has("-o") && !args.has("--layout-png") && !args.has("--faces-csv")) return;
    nlohmann::json options = to_json(pipeline.params());
    options["final"] = stage_name(final_stage);
    if (in.has_cut) options["cut"] = in.cut_source;
    const ExportInput input = export_input(in.file.mesh, in.disk, pipeline, final_stage, options, in.path);
    const ExportOptions o = export_options_from(args);
    if (args.has("-o")) {
        export_file(input, o, args.get("-o"));
        std::cout << "wrote " << args.get("-o") << " (" << stage_name(final_stage) << ")\n";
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
