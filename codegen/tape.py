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

Structural zeros never appear, so the Jacobians' sparsity patterns fall out exactly.
"""

import sympy as sp


class Tape:
    def __init__(self, prefix="t"):
        self.prefix = prefix
        self.stmts = []  # list of (Symbol, expr)
        self.defs = {}  # Symbol -> expr
        self.inputs = {}  # group -> list of Symbols
        self.input_index = {}  # Symbol -> (group, index)
        self._count = 0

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
        s = sp.Symbol(f"{self.prefix}{self._count}", real=True)
        self._count += 1
        self.stmts.append((s, expr))
        self.defs[s] = expr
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
