#pragma once
// The bfree subcommands. Each returns the process exit code:
// 0 ok, 1 usage, 2 bad input or I/O, 3 topology or solver failure (errors are thrown and
// mapped to codes by main).

namespace bfree::cli {

int cmd_info(int argc, char** argv);
int cmd_param(int argc, char** argv);
int cmd_metrics(int argc, char** argv);
int cmd_cut(int argc, char** argv);

constexpr int kExitOk = 0, kExitUsage = 1, kExitInput = 2, kExitFailure = 3;

// Throws IoError when what was printed so far did not reach standard output (a full disk, a
// closed pipe): asked before files are written, so that a failed run replaces none of them.
void require_stdout();

}  // namespace bfree::cli
