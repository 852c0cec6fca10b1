#!/usr/bin/env python3
"""Seeded bugs: plausible unsound edits of enclose/ (the validated enclosures) and certify/ (the certificates),
each applied to the source in turn; the area's test executables are rebuilt and run (not the [long] cases) and
the file is restored. A bug is caught when at least one test case fails. Prints a Markdown table per area
(enclose/README.md, "How the tests catch a lying enclosure"; certify/README.md, "How the tests catch a lying
certificate"). About a minute per enclose/ bug and three per certify/ bug on 2 cores with a warm build.

    python3 scripts/seeded-bugs.py [--area enclose|certify] [--build build] [--only NAME ...]
"""
import argparse
import os
import re
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SE = "enclose/sampled_enclosure.cpp"
PF = "enclose/plant_flow.hpp"
DU = "common/dual.hpp"

# name, what it breaks, file, text, replacement
ENCLOSE_BUGS = [
    ("point_dtau_dropped", "a point run's J without the controller's derivative", SE,
     ": control_on<DualInterval>(loop_, nominal_dual_, with_direction(at.x, e), ref_d).tau;",
     ": with_direction(at.tau_set, zero3()); (void)ref_d;"),
    ("remainder_at_start", "the state's Lagrange remainder taken at the start, not over the a-priori box", SE,
     "taylor_step<S, N>(a[i], b[i].c[N], h)", "taylor_step<S, N>(a[i], S(a[i].c[N] + S(0.0) * b[i].c[N]), h)"),
    ("remainder_force_at_start", "the remainder's signal series at the sample's start, not over its span", SE,
     "a.force = {force_series(a.t0), force_series(a.span)};", "a.force = {force_series(a.t0), force_series(a.t0)};"),
    ("picard_no_subset_check", "a Picard box accepted without checking it holds its own image", PF,
     "if (finite(next) && subset(next, b)) return next;", "if (finite(next)) return next;"),
    ("picard_half_span", "the Picard image over [0, h/2] instead of [0, h]", PF,
     "const Interval span(0.0, h.upper());", "const Interval span(0.0, h.upper() / 2);"),
    ("jacobian_apriori_is_start", "J's remainder over the start direction, not its a-priori enclosure", SE,
     "with_direction(at.x, direction), with_direction(bx, *cb), tau_d,",
     "with_direction(at.x, direction), with_direction(bx, direction), tau_d,"),
    ("held_form_centre_torque", "the held-torque form's centre image at the centre's torque, J held", SE,
     "const Vec3<Interval> tau_c = at.chain ? control_on<Interval>(loop_, nominal_, c, at.ref).tau : at.tau_set;",
     "const Vec3<Interval> tau_c = control_on<Interval>(loop_, nominal_, c, at.ref).tau;"),
    ("centred_s_centre_only", "the controller's s over a set narrowed to its value at the centre", SE,
     "s_set = within(s_set, centred(at_centre.s, ds, s_of, set));",
     "s_set = within(s_set, at_centre.s); (void)s_of;"),
    ("parameter_diagonal_zero", "the parameters' coordinates not carried from one sample to the next", SE,
     "jac(6 + k, 6 + k) = Interval(1.0);", "jac(6 + k, 6 + k) = Interval(0.0);"),
    ("parameter_column_zero", "J's parameter columns from the plant without the parameters' direction", SE,
     "column(plant_.along[k], plant_.along_series[k], IVec6::Constant(Interval(0.0)), tau_fixed, \"a parameter\");",
     "column(plant_.box_dual, plant_.box_dual_series, IVec6::Constant(Interval(0.0)), tau_fixed, \"a parameter\");"),
    ("disturbance_effect_half", "the bounded disturbance's effect within a sample halved", SE,
     "effect[i] = at.h * effect[i];", "effect[i] = Interval(0.5) * at.h * effect[i];"),
    ("pieces_tau_not_hulled", "τ over a set under the inclusion: the last piece's, not the hull of all pieces", SE,
     "hull(h.tau, meet(dt[0].tau[i].v, centred_on_piece(at_c.tau[i], dtau, piece, c)));",
     "h.tau = meet(dt[0].tau[i].v, centred_on_piece(at_c.tau[i], dtau, piece, c));"),
    ("centre_apriori_without_signal", "the centre's a-priori box computed without the disturbance signal", SE,
     "return plant_rhs<Interval>(plant_.centre, b, tau_c, at.f_span); };",
     "return plant_rhs<Interval>(plant_.centre, b, tau_c, zero3()); };"),
    ("second_derivative_bounded_at_kinks", "a second derivative bounded where the set straddles a kink", DU,
     "return {jump_hull(a.v, b.v), Interval::whole()};", "return {jump_hull(a.v, b.v), jump_hull(a.d, b.d)};"),
    ("centred_derivative_without_hessian", "the law's derivative over a set taken as its value at the centre", SE,
     "        v += g * coordinate;", "        (void)g, (void)coordinate;"),
    ("basis_column_axis_torque", "the factored J A's law column m from the derivative along axis m, not A's column", SE,
     "const Interval v = at.tau_along_basis[static_cast<std::size_t>(m)][i].d;",
     "const Interval v = (*at.tau_along)[static_cast<std::size_t>(m % 6)][i].d;"),
    ("basis_parameter_share_dropped", "the factored J A's J_x A without the parameters' share", SE,
     "for (Eigen::Index k = 0; k < n; ++k) v += jx(r, k) * point(set.basis(k, m));",
     "for (Eigen::Index k = 0; k < 6; ++k) v += jx(r, k) * point(set.basis(k, m));"),
    ("factored_spread_dropped", "the factored J A without the law's spread over the set (T taken as its midpoint)", SE,
     "spread[i] += Interval(radius(v, t_mid(i, m))) * Interval(boost::numeric::norm(set.r[m]));",
     "spread[i] += Interval(0.0) * Interval(boost::numeric::norm(set.r[m]));"),
    ("pieces_s_narrowed_to_set", "a joint piece's s_i narrowed to the set's before sat's derivative over the piece", SE,
     "const std::array<control::ControlOutput<DualInterval>, 6> ds = along(own);",
     "const std::array<control::ControlOutput<DualInterval>, 6> ds = along(s_set); (void)own;"),
    ("factored_generator_spread_dropped", "the factored J G without the law's spread along the zonotope part", SE,
     "spread[i] += Interval(radius(v, tg_mid(i, c)));", "spread[i] += Interval(0.0);"),
]


BB = "certify/branch_bound.cpp"
SD = "certify/sampled_data.cpp"
STL = "certify/settling.cpp"
NO = "certify/norms.cpp"
RE = "certify/reaching.cpp"
CERTIFY_BUGS = [
    ("bb_close_by_lower", "a box closed by its lower bound", BB, "      if (up < *below_) {",
     "      if (e.value.lower() < *below_) {"),
    ("bb_monotone_wrong_face", "monotonicity shrinks a box to its decreasing end", BB,
     "      if (o.enc.gradient[j].lower() > 0) {\n        o.box.lo[j] = o.box.hi[j];",
     "      if (o.enc.gradient[j].lower() > 0) {\n        o.box.hi[j] = o.box.lo[j];"),
    ("bb_partial_as_outside", "a box partly in D closed as outside it", BB, "    if (e.domain == Domain::Outside) {",
     "    if (e.domain != Domain::Inside) {"),
    ("sampled_half_ts", "R.sampled's margin with Ts/2", SD,
     "h.margin[i] = (Interval(sets.settling.eta[i]) - Interval(ts) * Interval(h.rho[i])).lower();",
     "h.margin[i] = (Interval(sets.settling.eta[i]) - Interval(ts / 2) * Interval(h.rho[i])).lower();"),
    ("sampled_rho_no_slope", "R.sampled's rho without its (1 + eps L) factor", SD,
     "const Interval rho = (Interval(1.0) + Interval(sets.set.epsilon[i]) * Interval(in.slope[i])) *",
     "const Interval rho = (Interval(1.0) + Interval(0.0) * Interval(sets.set.epsilon[i]) * Interval(in.slope[i])) *"),
    ("settling_half_reach", "R.settling's reaching time halved", STL,
     "(iv(std::abs(s0[i])) - iv(in.phi[i])) / iv(in.eta[i]));",
     "(iv(std::abs(s0[i])) - iv(in.phi[i])) / (iv(2.0) * iv(in.eta[i])));"),
    ("norms_gershgorin_upper", "Gershgorin's lower bound from the diagonal's upper end", NO,
     "    Interval r(s(i, i).lower());", "    Interval r(s(i, i).upper());"),
    ("norms_magnitude_upper_only", "an interval's magnitude as |upper end| only", NO,
     "  return std::max(std::abs(x.lower()), std::abs(x.upper()));", "  return std::abs(x.upper());"),
    ("reaching_minus_face_as_plus", "R.invariant's e-face at -eps checked at +eps", RE,
     "error_face_problem(sys, i, box, -set.epsilon[i], set.sigma[i]));",
     "error_face_problem(sys, i, box, set.epsilon[i], set.sigma[i]));"),
]

# area: its bugs and the test executables that must catch them
AREAS = {
    "enclose": (ENCLOSE_BUGS, ["tests_enclose"]),
    "certify": (CERTIFY_BUGS, ["tests_certify", "tests_check"]),
}

def run_one(build, tests, name, what, path, old, new):
    full = os.path.join(ROOT, path)
    with open(full, encoding="utf-8") as f:
        text = f.read()
    if text.count(old) != 1:
        return f"| `{name}` | {what} | site not found ({text.count(old)} matches): update the script |"
    try:
        with open(full, "w", encoding="utf-8") as f:
            f.write(text.replace(old, new))
        b = subprocess.run(["cmake", "--build", build, "-j2", "--target", *tests], cwd=ROOT, capture_output=True,
                           text=True)
        if b.returncode != 0:
            return f"| `{name}` | {what} | does not build: update the script |"
        env = dict(os.environ, AFSMC_SOURCE_DIR=ROOT)
        caught = []
        for exe in tests:
            t = subprocess.run([os.path.join(build, "bin", exe), "~[long]"], cwd=ROOT, env=env, capture_output=True,
                               text=True, timeout=1800)
            failed = re.search(r"test cases:\s*\d+\s*\|\s*\d+ passed\s*\|\s*(\d+) failed", t.stdout)
            if t.returncode != 0 and failed:
                cases = re.findall(r"-{79}\n((?:.+\n)+?)-{79}\n[^\n]*:\d+\n\.{79}", t.stdout)
                first = " ".join(cases[0].split()) if cases else "?"
                caught.append(f"{exe}: {failed.group(1)} case(s) fail, e.g. \"{first}\"")
        if not caught:
            return f"| `{name}` | {what} | **not caught** |"
        return f"| `{name}` | {what} | caught: {'; '.join(caught)} |"
    finally:
        with open(full, "w", encoding="utf-8") as f:
            f.write(text)

def main():
    ap = argparse.ArgumentParser(description="Seeded bugs in enclose/ or certify/ against their tests.")
    ap.add_argument("--area", choices=sorted(AREAS), default="enclose")
    ap.add_argument("--build", default=os.path.join(ROOT, "build"))
    ap.add_argument("--only", nargs="*", default=[])
    args = ap.parse_args()
    bugs, tests = AREAS[args.area]
    unknown = set(args.only) - {b[0] for b in bugs}
    if unknown:
        sys.exit(f"seeded-bugs: unknown bug {sorted(unknown)} in {args.area} (known: {', '.join(b[0] for b in bugs)})")
    print(f"| seeded bug | what it breaks | {', '.join(tests)} |")
    print("| --- | --- | --- |")
    for bug in bugs:
        if not args.only or bug[0] in args.only:
            print(run_one(args.build, tests, *bug), flush=True)
    # Rebuild the restored sources so that the build matches the tree again.
    subprocess.run(["cmake", "--build", args.build, "-j2", "--target", *tests], cwd=ROOT, capture_output=True)

if __name__ == "__main__":
    main()
