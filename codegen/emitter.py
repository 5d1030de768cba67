"""Emits plain C++ (raw const double* in/out, column-major, no heap, no Eigen) from tapes."""

import sympy as sp
from sympy.printing.c import C99CodePrinter


class Printer(C99CodePrinter):
    """C99 printer that writes small integer and half-integer powers as products and sqrt (no pow
    calls)."""

    def _print_Pow(self, expr):
        b, e = expr.args
        if e.is_Integer:
            n = int(e)
            if n == -1:
                return f"(1.0/{self.parenthesize(b, 1000)})"
            if 2 <= abs(n) <= 4:
                prod = "*".join([self.parenthesize(b, 1000)] * abs(n))
                return f"({prod})" if n > 0 else f"(1.0/({prod}))"
        if e == sp.Rational(1, 2):
            return f"std::sqrt({self._print(b)})"
        if e == sp.Rational(-1, 2):
            return f"(1.0/std::sqrt({self._print(b)}))"
        if e.is_Rational and e.q == 2 and 3 <= abs(e.p) <= 7:
            # b^(k/2) = b^((k-1)/2) sqrt(b): a sqrt and products instead of a pow call
            base = self.parenthesize(b, 1000)
            prod = "*".join([base] * ((abs(e.p) - 1) // 2) + [f"std::sqrt({self._print(b)})"])
            return f"({prod})" if e.p > 0 else f"(1.0/({prod}))"
        return super()._print_Pow(expr)

    def _print_Function(self, expr):
        name = type(expr).__name__
        if name in ("sin", "cos", "atan2", "sqrt", "tan"):
            return f"std::{name}({', '.join(self._print(a) for a in expr.args)})"
        return super()._print_Function(expr)

    def _print_Rational(self, expr):
        return f"{float(expr.p)}/{float(expr.q)}"


PRINTER = Printer()


def ccode(e):
    return PRINTER.doprint(e)


def count_ops(stmts):
    return int(sum(sp.count_ops(e) for _, e in stmts))


class FunctionSpec:
    """One emitted function: named array inputs, stacked outputs, Jacobians wrt chosen inputs."""

    def __init__(self, tape, name, doc, inputs, outputs, out_name, jac_wrt=(), scalar_inputs=(),
                 hessian=True):
        self.tape, self.name, self.doc = tape, name, doc
        self.inputs = inputs  # list of (name, symbols)  (symbols only for differentiable ones)
        self.outputs = outputs  # list of expressions
        self.out_name = out_name
        self.jac_wrt = list(jac_wrt)  # names of inputs
        self.scalar_inputs = list(scalar_inputs)
        self.hessian = hessian and bool(self.jac_wrt)  # also emit F_hess / F_hess_nz


def _reads(stmts, extra_exprs, input_syms):
    used = set()
    for _, e in stmts:
        used |= e.free_symbols
    for e in extra_exprs:
        if hasattr(e, "free_symbols"):
            used |= e.free_symbols
    lines = []
    for arr, syms in input_syms:
        for i, s in enumerate(syms):
            if s in used:
                lines.append(f"  const double {s.name} = {arr}[{i}];")
    return lines


def _body(stmts):
    return [f"  const double {s.name} = {ccode(e)};" for s, e in stmts]


def emit_function(spec, P_syms):
    """Returns (declarations, definitions, info) for F, F_jac and F_jac_nz."""
    t = spec.tape
    in_syms = [(n, s) for n, s in spec.inputs] + [("p", P_syms)]
    sig_in = ", ".join(f"const double* {n}" for n, _ in spec.inputs) + ", const double* p"
    sizes = {n: len(s) for n, s in spec.inputs}
    nout = len(spec.outputs)

    outs = [t.let(o) for o in spec.outputs]
    stmts = t.schedule(outs)
    decl, defs = [], []
    ops_primal = count_ops(stmts)
    doc = [f"/// {line}" for line in spec.doc.strip().splitlines()]
    size_doc = ", ".join(f"{n}[{sizes[n]}]" for n, _ in spec.inputs)
    decl += doc + [f"/// Sizes: {size_doc}, p[kNumParams] -> {spec.out_name}[{nout}]. "
                   f"{ops_primal} scalar operations.",
                   f"void {spec.name}({sig_in}, double* {spec.out_name});"]
    body = _reads(stmts, outs, in_syms) + _body(stmts)
    body += [f"  {spec.out_name}[{i}] = {ccode(o)};" for i, o in enumerate(outs)]
    defs += [f"void {spec.name}({sig_in}, double* {spec.out_name}) {{"] + body + ["}", ""]

    info = dict(name=spec.name, inputs=[(n, sizes[n]) for n, _ in spec.inputs], nout=nout,
                out_name=spec.out_name, ops_primal=ops_primal, jac=[])
    if not spec.jac_wrt:
        return decl, defs, info

    wrt_syms = []
    for n in spec.jac_wrt:
        wrt_syms += dict(spec.inputs)[n]
    _, jac = t.reverse_jacobian(outs, wrt_syms)
    # split by input block, column-major ordering of the pattern
    blocks = []
    off = 0
    for n in spec.jac_wrt:
        m = sizes[n]
        entries = sorted(((j - off, o, v) for (o, j), v in jac.items() if off <= j < off + m))
        blocks.append((n, m, [(o, j, v) for j, o, v in entries]))
        off += m
    jac_exprs = [v for _, _, ents in blocks for _, _, v in ents]
    stmts_j = t.schedule(outs + [v for v in jac_exprs if getattr(v, "is_Symbol", False)])
    ops_jac = count_ops(stmts_j)
    jac_args = ", ".join(f"double* {spec.out_name}_{n}" for n, _, _ in blocks)
    nz_args = ", ".join(f"double* {spec.out_name}_{n}_nz" for n, _, _ in blocks)

    for n, m, ents in blocks:
        rows = ", ".join(str(o) for o, _, _ in ents) or "0"
        cols = ", ".join(str(j) for _, j, _ in ents) or "0"
        decl += [f"/// Sparsity of d{spec.out_name}/d{n} ({nout}x{m}, column-major order): "
                 f"{len(ents)} non-zeros.",
                 f"inline constexpr int {spec.name}_{n}_nnz = {len(ents)};",
                 f"inline constexpr int {spec.name}_{n}_rows[] = {{{rows}}};",
                 f"inline constexpr int {spec.name}_{n}_cols[] = {{{cols}}};"]
    decl += [f"/// {spec.name} with its exact Jacobians, dense column-major "
             + ", ".join(f"{spec.out_name}_{n}[{nout}x{m}]" for n, m, _ in blocks)
             + f". {ops_jac} scalar operations.",
             f"void {spec.name}_jac({sig_in}, double* {spec.out_name}, {jac_args});",
             f"/// {spec.name} with the Jacobians' non-zeros only, in the order of the sparsity "
             "arrays above.",
             f"void {spec.name}_jac_nz({sig_in}, double* {spec.out_name}, {nz_args});"]
    nz_body = _reads(stmts_j, outs + jac_exprs, in_syms) + _body(stmts_j)
    nz_body += [f"  {spec.out_name}[{i}] = {ccode(o)};" for i, o in enumerate(outs)]
    for n, m, ents in blocks:
        nz_body += [f"  {spec.out_name}_{n}_nz[{k}] = {ccode(v)};" for k, (_, _, v) in
                    enumerate(ents)]
    # The dense variant is the non-zero one scattered over the sparsity pattern.
    in_args = ", ".join(n for n, _ in spec.inputs) + ", p"
    body = [f"  double nz_{n}[{max(len(ents), 1)}];" for n, _, ents in blocks]
    body += [f"  {spec.name}_jac_nz({in_args}, {spec.out_name}, "
             + ", ".join(f"nz_{n}" for n, _, _ in blocks) + ");"]
    for n, m, ents in blocks:
        dst = f"{spec.out_name}_{n}"
        body += [f"  std::memset({dst}, 0, sizeof(double) * {nout * m});",
                 f"  for (int k = 0; k < {spec.name}_{n}_nnz; ++k)",
                 f"    {dst}[{spec.name}_{n}_cols[k] * {nout} + {spec.name}_{n}_rows[k]] = nz_{n}[k];"]
    defs += [f"void {spec.name}_jac_nz({sig_in}, double* {spec.out_name}, {nz_args}) {{"] + \
        nz_body + ["}", ""]
    defs += [f"void {spec.name}_jac({sig_in}, double* {spec.out_name}, {jac_args}) {{"] + body + [
        "}", ""]
    info["ops_jac"] = ops_jac
    info["jac"] = [(n, m, len(ents)) for n, m, ents in blocks]
    info["pattern"] = {n: [(o, j) for o, j, _ in ents] for n, m, ents in blocks}
    if spec.hessian:
        d, df, hinfo = _emit_hessian(spec, outs, wrt_syms, in_syms, sig_in)
        decl += d
        defs += df
        info["hess"] = hinfo
    return decl, defs, info


def _emit_hessian(spec, outs, wrt_syms, in_syms, sig_in):
    """F_hess / F_hess_nz: H = sum_i w_i d^2 y_i / dz^2, z = the Jacobian's inputs stacked.

    The pattern is the lower triangle (row >= col) in column-major order; the dense variant is
    the non-zero one scattered into both triangles."""
    t = spec.tape
    nout, nz = len(outs), len(wrt_syms)
    w_syms = t.input("w", nout)
    low = t.weighted_hessian(outs, w_syms, wrt_syms)
    ents = sorted(((c, r, v) for (r, c), v in low.items()), key=lambda e: e[:2])  # column-major
    vals = [v for _, _, v in ents]
    # values are symbols, numbers or c*symbol (Tape.let leaves those to the compiler)
    val_syms = set().union(*(sp.sympify(v).free_symbols for v in vals))
    stmts = t.schedule(sorted(val_syms, key=lambda z: z.name))
    ops = count_ops(stmts)
    name, z = spec.name, "; ".join(spec.jac_wrt)
    rows = ", ".join(str(r) for _, r, _ in ents) or "0"
    cols = ", ".join(str(c) for c, _, _ in ents) or "0"
    sig = f"{sig_in}, const double* w"
    decl = [f"/// Sparsity of the lower triangle (row >= col) of {name}_hess ({nz}x{nz}, "
            f"z = [{z}], column-major order): {len(ents)} non-zeros.",
            f"inline constexpr int {name}_hess_dim = {nz};",
            f"inline constexpr int {name}_hess_nnz = {len(ents)};",
            f"inline constexpr int {name}_hess_rows[] = {{{rows}}};",
            f"inline constexpr int {name}_hess_cols[] = {{{cols}}};",
            f"/// Weighted Hessian H = sum_i w_i d^2 {spec.out_name}_i / dz^2, z = [{z}], "
            f"w[{nout}] (one weight per output of {name}) -> H[{nz}x{nz}], dense column-major, "
            f"both triangles written. {ops} scalar operations.",
            f"void {name}_hess({sig}, double* H);",
            f"/// The lower-triangle non-zeros of {name}_hess only, in the order of "
            f"{name}_hess_rows/_cols.",
            f"void {name}_hess_nz({sig}, double* H_nz);"]
    args = in_syms + [("w", w_syms)]
    used = val_syms.union(*(e.free_symbols for _, e in stmts))
    body = _reads(stmts, vals, args)
    body += [f"  (void){n};" for n, syms in args if not used.intersection(syms)]  # constant H
    body += _body(stmts) + [f"  H_nz[{k}] = {ccode(v)};" for k, (_, _, v) in enumerate(ents)]
    defs = [f"void {name}_hess_nz({sig}, double* H_nz) {{"] + body + ["}", ""]
    in_args = ", ".join(n for n, _ in spec.inputs) + ", p, w"
    defs += [f"void {name}_hess({sig}, double* H) {{",
             f"  double nz[{max(len(ents), 1)}];",
             f"  {name}_hess_nz({in_args}, nz);",
             f"  std::memset(H, 0, sizeof(double) * {nz * nz});",
             f"  for (int k = 0; k < {name}_hess_nnz; ++k) {{",
             f"    const int r = {name}_hess_rows[k], c = {name}_hess_cols[k];",
             f"    H[c * {nz} + r] = nz[k];",
             f"    H[r * {nz} + c] = nz[k];",
             "  }",
             "}", ""]
    hinfo = dict(dim=nz, nnz=len(ents), ops=ops, pattern=[(r, c) for c, r, _ in ents])
    return decl, defs, hinfo


def emit_step(model_name, qdd_info, nq, nu):
    """Semi-implicit Euler (eq. 16): v+ = v + dt f(x,u); q+ = q + dt v+; and its Jacobians
    composed from the sparse Jacobian of f, so A and B cost O(nnz(f_x) + nnz(f_u))."""
    nx = 2 * nq
    f = qdd_info["name"]
    decl = [
        f"/// Semi-implicit Euler step of {model_name} (paper eq. 16): qdot+ = qdot + dt*qdd(x,u),",
        "/// q+ = q + dt*qdot+. Sizes: "
        f"x[{nx}], u[{nu}], p[kNumParams], dt [s] -> x_next[{nx}].",
        f"void {model_name}_step(const double* x, const double* u, const double* p, double dt, "
        "double* x_next);",
        f"/// The step with its exact Jacobians A = dx_next/dx [{nx}x{nx}] and B = dx_next/du "
        f"[{nx}x{nu}], dense column-major.",
        f"void {model_name}_step_jac(const double* x, const double* u, const double* p, double dt, "
        "double* x_next, double* A, double* B);",
    ]
    defs = [
        f"void {model_name}_step(const double* x, const double* u, const double* p, double dt, "
        "double* x_next) {",
        f"  double qdd[{nq}];",
        f"  {f}(x, u, p, qdd);",
        f"  for (int i = 0; i < {nq}; ++i) {{",
        f"    const double v = x[{nq} + i] + dt * qdd[i];",
        f"    x_next[{nq} + i] = v;",
        "    x_next[i] = x[i] + dt * v;",
        "  }",
        "}",
        "",
        f"void {model_name}_step_jac(const double* x, const double* u, const double* p, double dt, "
        "double* x_next, double* A, double* B) {",
        f"  double qdd[{nq}];",
        f"  double fx[{max(qdd_info['jac'][0][2], 1)}];",
        f"  double fu[{max(qdd_info['jac'][1][2], 1)}];",
        f"  {f}_jac_nz(x, u, p, qdd, fx, fu);",
        f"  for (int i = 0; i < {nq}; ++i) {{",
        f"    const double v = x[{nq} + i] + dt * qdd[i];",
        f"    x_next[{nq} + i] = v;",
        "    x_next[i] = x[i] + dt * v;",
        "  }",
        f"  std::memset(A, 0, sizeof(double) * {nx * nx});",
        f"  std::memset(B, 0, sizeof(double) * {nx * nu});",
        "  const double dt2 = dt * dt;",
    ]
    # Straight-line composition over the known sparsity pattern (no index arrays at run time).
    fx_at = {rc: k for k, rc in enumerate(qdd_info["pattern"]["x"])}
    for i in range(nq):
        defs.append(f"  A[{i * nx + i}] = 1.0;")
        defs.append(f"  A[{(nq + i) * nx + nq + i}] = 1.0;")
    for j in range(nx):
        for i in range(nq):
            k = fx_at.get((i, j))
            ident_q = 1.0 if j == i else 0.0          # dq+/dq
            dt_q = j == nq + i                         # dq+/dv = dt I
            if k is None and not dt_q:
                continue
            terms_q = []
            if dt_q:
                terms_q.append("dt")
            if k is not None:
                terms_q.append(f"dt2 * fx[{k}]")
            if ident_q:
                terms_q.insert(0, "1.0")
            defs.append(f"  A[{j * nx + i}] = {' + '.join(terms_q)};")
            if k is not None:
                ident_v = " + 1.0" if j == nq + i else ""
                defs.append(f"  A[{j * nx + nq + i}] = dt * fx[{k}]{ident_v};")
    for k, (i, j) in enumerate(qdd_info["pattern"]["u"]):
        defs.append(f"  B[{j * nx + i}] = dt2 * fu[{k}];")
        defs.append(f"  B[{j * nx + nq + i}] = dt * fu[{k}];")
    defs += ["}", ""]
    return decl, defs
