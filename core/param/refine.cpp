#include "core/param/refine.h"

#include <chrono>
#include <sstream>

#include "core/param/free_conformal.h"
#include "core/timing.h"

namespace bfree {
namespace {

double energy_of(const PoissonSystem& s, const RowMatrix2d& UV) {
    return (UV.transpose() * (s.L * UV)).trace() - 2.0 * (s.b.transpose() * UV).trace() + s.constant;
}

}  // namespace

double arap_energy(const Mesh& mesh, const RowMatrix2d& UV) { return energy_of(free_conformal_system(mesh, UV), UV); }

StageResult refine_arap(const DiskGeometry& disk, const RowMatrix2d& UV, const RefineParams& params, SolverCache* cache) {
    const auto t0 = std::chrono::steady_clock::now();
    StageResult r;
    r.UV = UV;
    PoissonSystem system = free_conformal_system(disk, r.UV);
    const double e0 = energy_of(system, r.UV);
    double e = e0;
    int steps = 0;
    bool converged = false;
    while (steps < params.iterations && !converged) {
        SolveInfo info;
        r.UV = solve_pinned(disk, system, r.UV, cache, "refined", info);
        r.solve.factor_seconds += info.factor_seconds;
        r.solve.analyze_seconds += info.analyze_seconds;
        r.solve.solve_seconds += info.solve_seconds;
        r.solve.residual = std::max(r.solve.residual, info.residual);
        r.solve.unknowns = info.unknowns;
        r.solve.method = info.method;
        r.solve.reused_factor = info.reused_factor;
        ++steps;
        system = free_conformal_system(disk, r.UV);  // the next step's system gives this map's energy
        const double e_new = energy_of(system, r.UV);
        converged = e - e_new <= params.tolerance * e;
        e = e_new;
    }
    std::ostringstream note;
    note << "refine: " << steps << " local/global steps, ARAP energy " << e0 << " -> " << e
         << (converged ? " (converged)" : " (step limit)");
    r.diagnostics = diagnose(disk, r.UV, &r.metrics);
    r.diagnostics.notes.push_back(note.str());
    r.seconds = seconds_since(t0);
    r.solve.assemble_seconds = r.seconds - r.solve.factor_seconds - r.solve.analyze_seconds - r.solve.solve_seconds;
    return r;
}

}  // namespace bfree
