"""A straight-line program ("tape") of SymPy assignments with exact differentiation.

Why a tape and not one big expression: the TRB dynamics written as a single SymPy expression
and differentiated symbolically blows up (thousands of operations, minutes of CSE). Here every
intermediate quantity is its own symbol, each assignment is a small expression of earlier
symbols, and derivatives are propagated by the chain rule over the assignments:

* `jvp` (forward mode) adds the directional derivative of chosen symbols as new assignments;
  the contact acceleration uses it for d/dt of the contact frame.
* `reverse_jacobian` (reverse mode) gives d(outputs)/d(inputs) as new assignments. Reverse mode
  is the right one here: the 14 accelerations depend on up to 23 of the 42 inputs, while each
  intermediate feeds only a few outputs (the torso's 3x3 chains collapse into one 3x3 product).
* `weighted_hessian` (edge pushing: one reverse sweep with first- and symmetric second-order
  adjoints, seeded with weight symbols w) gives the lower triangle of
  H = sum_i w_i d^2 y_i / dz^2 as new assignments.

Structural zeros never appear, so the Jacobians' and Hessians' sparsity patterns fall out exactly.
"""

import sympy as sp


class Tape:
    def __init__(self, prefix="t"):
        self.prefix = prefix
        self.stmts = []  # list of (Symbol, expr)
        self.defs = {}  # Symbol -> expr
        self.inputs = {}  # group -> list of Symbols
        self.input_index = {}  # Symbol -> (group, index)
        self._counts = {prefix: 0}  # per symbol prefix
        self.dedupe = False  # let() returns the symbol of an identical earlier expression
        self._memo = {}  # expr -> first symbol recorded for it

    # ---- building ------------------------------------------------------------------------
    def input(self, group, n):
        syms = [sp.Symbol(f"{group}_{i}", real=True) for i in range(n)]
        self.inputs[group] = syms
        for i, s in enumerate(syms):
            self.input_index[s] = (group, i)
        return syms

    def let(self, expr):
        """Records `expr` as a new intermediate unless it is trivial; returns its symbol."""
        expr = sp.sympify(expr)
        if expr.is_Number or expr.is_Symbol:
            return expr
        if (expr.is_Mul and len(expr.args) == 2 and expr.args[0].is_Number
                and expr.args[1].is_Symbol):
            return expr  # c*s: let the compiler fold it where it is used
        if self.dedupe:
            known = self._memo.get(expr)
            if known is not None:
                return known
        k = self._counts.setdefault(self.prefix, 0)
        self._counts[self.prefix] = k + 1
        s = sp.Symbol(f"{self.prefix}{k}", real=True)
        self.stmts.append((s, expr))
        self.defs[s] = expr
        self._memo.setdefault(expr, s)
        return s

    def vec(self, exprs):
        return [self.let(e) for e in exprs]

    # ---- forward mode ----------------------------------------------------------------------
    def jvp(self, targets, seeds):
        """Directional derivatives of `targets` given tangents `seeds` {input symbol: expr}."""
        tangent = dict(seeds)
        needed = self._ancestors(targets)
        for s, e in list(self.stmts):
            if s not in needed:
                continue
            acc = 0
            for a in e.free_symbols:
                ta = tangent.get(a)
                if ta is None or ta == 0:
                    continue
                acc += sp.diff(e, a) * ta
            if acc != 0:
                tangent[s] = self.let(acc)
        return [tangent.get(t, sp.Integer(0)) if t.is_Symbol else sp.Integer(0) for t in targets]

    # ---- reverse mode ----------------------------------------------------------------------
    def reverse_jacobian(self, outputs, wrt):
        """Jacobian entries d outputs[o] / d wrt[j] as {(o, j): symbol-or-number}, exact and sparse.

        `outputs` are tape symbols or expressions of them; `wrt` are input symbols.
        """
        outs = [self.let(o) for o in outputs]
        wrt_index = {s: j for j, s in enumerate(wrt)}
        contrib = {}  # symbol -> {o: [terms]}

        def add(sym, o, term):
            contrib.setdefault(sym, {}).setdefault(o, []).append(term)

        for o, s in enumerate(outs):
            if s.is_Symbol:
                add(s, o, sp.Integer(1))
        needed = self._ancestors(outs)
        jac = {}
        for s, e in reversed(self.stmts):
            if s not in needed or s not in contrib:
                continue
            adj = {o: self.let(sp.Add(*terms)) for o, terms in contrib.pop(s).items()}
            for a in sorted(e.free_symbols, key=lambda z: z.name):
                if a not in self.defs and a not in wrt_index:
                    continue  # parameter or non-differentiated input
                da = self.let(sp.diff(e, a))
                if da == 0:
                    continue
                for o, ad in adj.items():
                    add(a, o, da * ad if ad != 1 else da)
        for a, per_out in contrib.items():
            if a in wrt_index:
                for o, terms in per_out.items():
                    v = self.let(sp.Add(*terms))
                    if v != 0:
                        jac[(o, wrt_index[a])] = v
        return outs, jac

    def weighted_hessian(self, outputs, weights, wrt, prefix="h"):
        """Lower triangle of H = sum_o weights[o] d^2 outputs[o] / d wrt^2 as {(r, c): value}
        with r >= c, exact and sparse. `weights` are symbols never differentiated (an input group).

        Edge pushing (Gower & Mello 2012): one reverse sweep carries the first-order adjoints
        abar (seeded with `weights`) and a symmetric second-order adjoint W over pairs of
        symbols. At the assignment s = e(a_1..a_k), read in reverse order:
          pushing:  W(s, p) moves to W(a_j, p) times de/da_j (twice that when a_j = p), and
                    W(s, s) to W(a_j, a_l) times de/da_j de/da_l;
          creating: W(a_j, a_l) += abar_s d^2e/da_j da_l;
          adjoint:  abar_{a_j} += abar_s de/da_j.
        What is left on pairs of `wrt` symbols is H. W is stored as one triangle, so no entry of
        H is formed twice (reverse over reverse forms both H(r, c) and H(c, r)), and structural
        zeros never appear.

        The new assignments are named `<prefix><k>` (their own numbering, so the symbols of
        everything recorded afterwards do not depend on whether Hessians were built), and
        identical expressions share one symbol (the partials of one assignment are formed once).
        """
        saved = self.prefix, self.dedupe
        self.prefix, self.dedupe = prefix, True
        try:
            return self._edge_pushing(outputs, weights, wrt)
        finally:
            self.prefix, self.dedupe = saved

    def _edge_pushing(self, outputs, weights, wrt):
        outs = [self.let(o) for o in outputs]
        wrt_index = {s: j for j, s in enumerate(wrt)}
        order = {s: k for k, (s, _) in enumerate(self.stmts)}  # W keys: later symbol first
        order.update({s: -1 - j for j, s in enumerate(wrt)})
        active = set(wrt)  # symbols that depend on `wrt`; everything else is a constant here
        for s, e in self.stmts:
            if not e.free_symbols.isdisjoint(active):
                active.add(s)
        by_order = lambda z: order[z]  # noqa: E731

        adj = {}  # symbol -> [terms of its first-order adjoint]
        for s, w in zip(outs, weights):
            if s in active and w != 0:
                adj.setdefault(s, []).append(w)
        W = {}  # (a, b), order[a] >= order[b] -> [terms]
        partners = {}  # symbol -> symbols it shares a W entry with

        def add(a, b, term):
            k = (a, b) if order[a] >= order[b] else (b, a)
            if k not in W:
                W[k] = []
                partners.setdefault(a, set()).add(b)
                partners.setdefault(b, set()).add(a)
            W[k].append(term)

        needed = self._ancestors(outs)
        for s, e in reversed(self.stmts):
            if s not in needed or s not in active:
                continue
            mine = sorted(partners.pop(s, ()), key=by_order)
            if s not in adj and not mine:
                continue
            args = sorted((a for a in e.free_symbols if a in active), key=by_order)
            d = {}
            for a in args:
                da = self.let(sp.diff(e, a))
                if da != 0:
                    d[a] = da
            # pushing
            Ws = {}
            for q in mine:
                k = (s, q) if order[s] >= order[q] else (q, s)
                Ws[q] = self.let(sp.Add(*W.pop(k)))
                if q != s:
                    partners[q].discard(s)
            wss = Ws.pop(s, 0)
            for q, wq in Ws.items():
                if wq != 0:
                    for a, da in d.items():
                        add(a, q, (2 if a == q else 1) * da * wq)
            if wss != 0:
                da = list(d.items())
                for j, (a, fa) in enumerate(da):
                    for b, fb in da[j:]:
                        add(a, b, fa * fb * wss)
            # creating, then the first-order adjoint
            if s in adj:
                ab = self.let(sp.Add(*adj.pop(s)))
                if ab != 0:
                    for j, a in enumerate(args):
                        ea = sp.diff(e, a)
                        for b in args[j:]:
                            eab = sp.diff(ea, b)
                            if eab != 0:
                                add(a, b, self.let(eab) * ab)
                    for a, da in d.items():
                        adj.setdefault(a, []).append(da * ab if da != 1 else ab)
        hess = {}
        for (a, b), terms in W.items():
            if a in wrt_index and b in wrt_index:
                v = self.let(sp.Add(*terms))
                if v != 0:
                    r, c = wrt_index[a], wrt_index[b]
                    hess[(max(r, c), min(r, c))] = v
        return hess

    # ---- helpers ---------------------------------------------------------------------------
    def _ancestors(self, targets):
        seen = set()
        stack = [t for t in targets if getattr(t, "is_Symbol", False)]
        while stack:
            s = stack.pop()
            if s in seen:
                continue
            seen.add(s)
            e = self.defs.get(s)
            if e is not None:
                stack.extend(e.free_symbols)
        return seen

    def schedule(self, targets):
        """The statements needed for `targets`, in program order."""
        need = self._ancestors(targets)
        return [(s, e) for s, e in self.stmts if s in need]


# ---- small vector algebra on the tape --------------------------------------------------------
def cross(t, a, b):
    return t.vec([a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]])


def dot(t, a, b):
    return t.let(sum(x * y for x, y in zip(a, b)))


def matvec(t, M, v):
    return t.vec([sum(M[i][j] * v[j] for j in range(len(v))) for i in range(len(M))])


def matTvec(t, M, v):
    return t.vec([sum(M[j][i] * v[j] for j in range(len(v))) for i in range(len(M[0]))])
