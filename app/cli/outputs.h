#pragma once
// The files `bfree param` writes from a finished run besides the table and the JSON report:
// the textured mesh (-o OUT.glb|OUT.gltf|OUT.obj), the UV layout picture and the per-face CSV.
// Kept apart from cmd_param so that command only parses, runs and reports.
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "app/cli/args.h"
#include "app/cli/input.h"
#include "app/io/export_input.h"
#include "core/pipeline/pipeline.h"

namespace bfree::cli {

// Options of the export, merged into param's parser.
inline const std::set<std::string> kExportValueOptions = {"--texture-size", "--checkers", "--bake-heatmap",
                                                          "--layout-png", "--faces-csv"};
inline const std::set<std::string> kExportFlags = {"--all-stages-uv"};

// --texture-size N --checkers N --all-stages-uv --bake-heatmap qc|area; UsageError when bad.
ExportOptions export_options_from(const Args& args);

// Before the run, so a typo costs no solve and a failure leaves no file: the options parse,
// -o has a known extension (IoError, exit 2), --layout-png ends in .png, --faces-csv in .csv,
// --report in .json, no two outputs share a name, and every output's folder is writable.
void check_export_args(const Args& args);

// IoError when an output (path, the option that writes it) is one of the run's input files, or a
// file a .gltf input reads (its .bin, its images): the run would replace what it reads
// (`bfree cut elk.off --auto -o elk.off` had turned the mesh into an edge list).
void require_not_input(const std::vector<std::pair<std::string, std::string>>& outputs, const std::vector<std::string>& inputs);

// DIR/<stage>.obj, the --stages-dir file of a stage.
std::string stage_file(const std::string& dir, Stage stage);

// After a successful run: writes the --stages-dir files (same form as -o OUT.obj), -o, the
// layout picture and the CSV (each all-or-nothing) and prints one "wrote ..." line per output.
// Throws IoError naming a file that cannot be written.
void write_exports(const Args& args, const Input& input, const Pipeline& pipeline, Stage final_stage);

}  // namespace bfree::cli
