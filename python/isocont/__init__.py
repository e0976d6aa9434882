"""isocont: harmonic balance and continuation for nonlinear vibration isolators.

A Python binding of the isocont C libraries (libiso, libopt, libcont): a
CPython C-API extension (``isocont._isocont``) that calls the libraries
directly, with numpy arrays in and out.  See doc/python.md.

    >>> import isocont
    >>> r = isocont.frf("duffing", zeta=0.01)
    >>> r.peak["A1"], r.folds
    >>> r.to_json() == open("frf.json").read()   # as ``isocont frf --json``

Errors are ``isocont.Error`` (a ValueError) with the library's message.
Ctrl-C during a computation raises ``isocont.Interrupted`` (a
KeyboardInterrupt) whose ``result`` holds the points computed so far.
"""

import json as _json

import numpy as _np

from . import _isocont

__all__ = ["Error", "Interrupted", "models", "frf", "FRFResult", "System",
           "optimise", "optimize", "taylor_map", "Result",
           "folds", "FoldsResult", "mount", "cont",
           "backbone", "orbit"]

Error = _isocont.Error


class Interrupted(KeyboardInterrupt):
    """Ctrl-C stopped a computation; ``result`` holds what was finished
    (its ``status`` is ``"interrupted"``)."""

    def __init__(self, result):
        super().__init__("interrupted: kept %d points" % _npoints(result))
        self.result = result


def _npoints(result):
    try:
        return len(result.Omega)
    except AttributeError:
        return 0


def models():
    """Every model as a dict: ``name``, ``doc``, ``base_excited``,
    ``params`` (``name``, ``kind`` group/physical/option, ``unit``,
    ``default`` or None, ``doc``), ``presets`` (``name``, ``doc``,
    ``settings``) and ``default_range`` (Omega range or None)."""
    return _isocont.models()


def _number(name, value):
    """The text of one setting NAME=VALUE (exact: repr of the float)."""
    if isinstance(value, bool) or not isinstance(value, (int, float, _np.number)):
        raise Error("setting %s: a number is needed, not %r" % (name, value))
    return "%s=%r" % (name, float(value))


def _settings(preset, settings):
    """Presets first (a name or a list of names), then the settings in the
    order given, as the CLI applies ``--preset P --set NAME=VALUE``."""
    out = []
    if preset is not None:
        for p in ([preset] if isinstance(preset, str) else list(preset)):
            out.append((True, str(p)))
    for name, value in settings.items():
        out.append((False, _number(name, value)))
    return out


def _range(rng):
    if rng is None:
        return None, None
    try:
        w0, w1 = rng
        return float(w0), float(w1)
    except (TypeError, ValueError):
        raise Error("range: a pair (W0, W1), not %r" % (rng,)) from None


class FRFResult:
    """A frequency response: one entry per continuation point in the numpy
    arrays ``Omega``, ``A1``, ``phase_deg``, ``xmax``, ``Tr`` (float64),
    ``stable`` (int8: 1 stable, 0 unstable, -1 not computed), ``events``
    (labels as the CSV's event column), the harmonic coefficients ``X``
    (points x coefficients, columns named by ``coef_names``), and the
    summary of ``isocont frf --json``: ``peak``, ``peak_stable``,
    ``maxima``, ``folds``, ``bifurcations``, ``unstable``, ``time_s``,
    ``status``, ``message``, ``summary`` (the whole JSON as a dict)."""

    def __init__(self, d):
        self.Omega = d["Omega"]
        self.A1 = d["A1"]
        self.phase_deg = d["phase_deg"]
        self.xmax = d["xmax"]
        self.Tr = d["Tr"]
        self.stable = d["stable"]
        self.events = d["events"]
        self.X = d["X"]
        self.coef_names = d["coef_names"]
        self.ndof = d["ndof"]
        self.interrupted = d["interrupted"]
        text = d["json"]
        self._json = text
        self.summary = _json.loads(text)
        s = self.summary
        self.model = s["model"]
        self.params = s["params"]
        self.harmonics = s["harmonics"]
        self.samples = s["samples"]
        self.peak = s["peak"]
        self.peak_stable = s["peak_stable"]
        self.maxima = s["maxima"]
        self.folds = s["folds"]
        self.bifurcations = s["bifurcations"]
        self.unstable = s["unstable"]
        self.time_s = s["time_s"]
        self.status = s["status"]
        self.message = s["message"]
        self.warning = s["warning"]

    def to_json(self):
        """The JSON summary, the text ``isocont frf ... --json FILE`` writes
        for the same settings (``status`` "interrupted" after Ctrl-C)."""
        return self._json

    def coeff(self, name):
        """The column of harmonic coefficient ``name`` (``c0``, ``a1``,
        ``b1``, ...; ``a1_0`` etc. for systems) over the points."""
        try:
            return self.X[:, self.coef_names.index(name)]
        except ValueError:
            raise Error("no coefficient %r (have %s)"
                        % (name, ", ".join(self.coef_names))) from None

    def __len__(self):
        return len(self.Omega)

    def __repr__(self):
        pk = self.peak
        return ("<FRFResult %s: %d points, H = %d, peak A1 = %s at Omega = %s, "
                "%d folds, status %s>"
                % (self.model, len(self), self.harmonics,
                   pk and pk["A1"], pk and pk["Omega"], len(self.folds),
                   self.status))


def _model_args(model):
    """(name, file, text, force) of a model argument: a registered name, a
    System, or a Python force callable."""
    if isinstance(model, System):
        return None, model.path, model.text, None
    if isinstance(model, str):
        return model, None, None, None
    if callable(model):
        return None, None, None, model
    raise Error("model: a model name, an isocont.System or a force "
                "callable f(x, xdot), not %r" % (model,))


def frf(model="duffing", harmonics=7, range=None, stability="auto",
        preset=None, samples=0, harmonic_set=None, max_points=0, ds=0.0,
        ds_max=0.0, force=None, force_jac=None, check_harmonics=True,
        **settings):
    """The frequency response of ``model`` by harmonic balance and
    pseudo-arclength continuation, as ``isocont frf MODEL``.

    model: a name of ``models()``, an ``isocont.System``, or a Python
    callable ``f(x, xdot)`` (vectorised over the AFT samples) for the
    oscillator x'' + 2 zeta x' + x + f(x, x') = F cos(Omega tau)
    (settings ``zeta``, ``F``); ``force_jac(x, xdot)`` may return
    ``(df/dx, df/dxdot)``, else libcont uses finite differences.
    check_harmonics=False skips the harmonic-convergence check (the
    comparison with H_ref = 2 H + 1, doc/methods.md, "Harmonic
    convergence"; JSON "harmonic_convergence": null), which costs about
    as much as the trace, for studies of many FRFs.
    range: (W0, W1), default the model's range.  stability: "auto" (the
    CLI's default: Hill for one DOF, the variational method from two),
    "hill", "variational", "monodromy" or "none".  preset: a preset name (or a
    list), applied before the settings; settings: NAME=VALUE as ``--set``.
    The GIL is released while the trace runs.  Returns an FRFResult;
    Ctrl-C raises Interrupted with the points so far."""
    name, file, text, f = _model_args(model)
    if force is not None:
        f = force
    w0, w1 = _range(range)
    d = _isocont.frf(name, file, text, _settings(preset, settings),
                     int(harmonics), w0, w1, str(stability), int(samples),
                     harmonic_set, int(max_points), float(ds), float(ds_max),
                     force=f, force_jac=force_jac,
                     check_harmonics=bool(check_harmonics))
    r = FRFResult(d)
    if r.interrupted:
        raise Interrupted(r)
    return r


class System:
    """A user's n-DOF system (doc/systems.md): ``System.from_json(path)``
    or ``System.from_dict(d)``.  ``M``, ``C``, ``K`` are numpy arrays
    (C zero for Rayleigh damping), ``dofs`` the DOF names, ``params`` the
    file's parameters; ``.frf(...)`` takes the arguments of isocont.frf."""

    def __init__(self, path=None, text=None):
        self.path = path
        self.text = text
        info = _isocont.system_info(path, text)
        self.M = info["M"]
        self.C = info["C"]
        self.K = info["K"]
        self.dofs = info["dofs"]
        self.params = dict(zip(info["params"], info["param_defaults"]))
        self.output = info["output"]
        self.rayleigh = info["rayleigh"]
        self.base = info["base"]

    @classmethod
    def from_json(cls, path):
        """The system of a system file (also a six-DOF mount file)."""
        return cls(path=str(path))

    @classmethod
    def from_dict(cls, d):
        """The system of a dict in the system-file layout (numpy arrays
        are accepted for matrices)."""
        def conv(o):
            if isinstance(o, _np.ndarray):
                return o.tolist()
            if isinstance(o, _np.generic):
                return o.item()
            raise TypeError("not JSON: %r" % (o,))
        return cls(text=_json.dumps(d, default=conv))

    def frf(self, **kw):
        """isocont.frf of this system."""
        return frf(self, **kw)

    def __repr__(self):
        return "<System %d DOFs %s, output %s>" % (len(self.dofs), self.dofs,
                                                  self.output)


class FoldsResult(dict):
    """The fold curves of ``isocont folds`` (the keys of its JSON):
    ``curves`` (each a dict of arrays ``param``, ``Omega``, ``A1`` and a
    ``status``), ``cusps`` (arrays), ``folds_at_start``, ``status``."""

    def __getattr__(self, k):
        try:
            return self[k]
        except KeyError:
            raise AttributeError(k) from None


def folds(model, param, range, harmonics=1, omega_range=None, start=None,
          preset=None, **settings):
    """Fold curves (jump region) of ``model`` in the parameter ``param``
    over ``range`` = (Q0, Q1), as ``isocont folds MODEL --param P
    --range Q0:Q1``.  Ctrl-C raises Interrupted with the curves so far."""
    name, file, _, _ = _model_args(model)
    q0, q1 = _range(range)
    w0, w1 = _range(omega_range)
    kw = {}
    if start is not None:
        kw["start"] = float(start)
    d = _isocont.folds(name, file, _settings(preset, settings), str(param),
                       q0, q1, int(harmonics), w0, w1, **kw)
    r = FoldsResult(d)
    if r.pop("interrupted"):
        raise Interrupted(r)
    return r


def cont(model, param, range, omega, harmonics=None, preset=None,
         **settings):
    """Continuation of the periodic response of ``model`` in its parameter
    ``param`` over ``range`` = (Q0, Q1) at the fixed frequency ratio
    ``omega``, as ``isocont cont MODEL --param P --range Q0:Q1 --omega W``
    (doc/methods.md); ``harmonics`` None: the CLI's default.  Returns the
    keys ``param`` (the name), ``harmonics``,
    ``npoints``, ``points`` {param, Omega, A1, phase_deg, xmax: float64
    arrays; stable: int8, 1, 0, -1 = not computed}, ``folds`` {param,
    Omega, A1}, ``time_s``, ``status``, ``message``.  Ctrl-C raises
    Interrupted with the points so far."""
    name, file, _, _ = _model_args(model)
    q0, q1 = _range(range)
    if q0 is None or q1 is None:
        raise Error("cont: range (Q0, Q1) is needed")
    r = Result(_isocont.cont(name, file, _settings(preset, settings),
                             str(param), q0, q1, float(omega),
                             0 if harmonics is None else int(harmonics)))
    if r.pop("interrupted"):
        raise Interrupted(r)
    return r


def backbone(model, mode=1, dof=0, range=None, harmonics=None, preset=None,
             **settings):
    """The backbone curve (nonlinear mode ``mode`` of the linearisation at
    rest, extended periodic motion concept) of ``model``, as ``isocont
    backbone MODEL --mode N --dof D --range A0:A1`` (doc/methods.md,
    "Backbone curves and nonlinear modes"): ``dof`` the index of the DOF
    whose first-harmonic amplitude is continued over ``range`` (default
    (0.01, 1); needed for system files); ``harmonics`` None: the CLI's
    default.  Returns the keys ``mode``, ``dof``, ``harmonics``,
    ``range``, ``omega_linear``, ``npoints``, ``points`` {Omega, A1, xmax,
    damping_ratio, amplitude, xi: float64 arrays}, ``time_s``,
    ``status``, ``message``."""
    name, file, _, _ = _model_args(model)
    a0, a1 = _range(range)
    return Result(_isocont.backbone(
        name, file, _settings(preset, settings), int(mode), int(dof), a0, a1,
        0 if harmonics is None else int(harmonics)))


def orbit(model, omega, branch="upper", harmonics=None, points=256,
          preset=None, **settings):
    """The periodic solution(s) of ``model`` at ``omega``, as ``isocont
    orbit MODEL --omega W --branch upper|lower|all`` (doc/methods.md,
    "Orbits at one frequency"): every solution of the FRF at that Omega,
    refined by Newton and reconstructed over one period at ``points``
    samples.  Returns the keys ``model``, ``Omega``, ``harmonics``,
    ``nsolutions``, ``solutions`` (a list of {index, A1, xmax, stable, t,
    theta, dofs {NAME: {q, v, f}}}, float64 arrays: displacement, velocity
    and nonlinear force over the period), ``status``, ``message``."""
    name, file, _, _ = _model_args(model)
    return Result(_isocont.orbit(
        name, file, _settings(preset, settings), float(omega), str(branch),
        0 if harmonics is None else int(harmonics), int(points)))


def mount(analysis, model, axis="Z", range=None, npoints=0,
          accel=(0.0, 0.0, -1.0), psd=None, amplitude=20.0, duration=0.011,
          time=None, zeta=0.05):
    """Analyses of a six-DOF mount file (doc/mount-nonlinear.md), as
    ``isocont mount ANALYSIS --model FILE``, with the keys of its JSON:

    - ``modal``: ``frequencies_hz``, ``modes`` (6 x 6, mode j in row j),
      ``effective_mass_fraction``, ``effective_mass``, ``loss_factors``,
      ``elastic_centre``;
    - ``static`` (``accel`` in g, default gravity along -Z): ``cg``
      (translation m, rotation rad), ``isolators`` {name: {global,
      local}}, ``points``;
    - ``harmonic`` (``axis`` X, Y or Z, ``range`` (F0, F1) in Hz,
      ``npoints`` per decade): ``points`` {cg | name: {freq_hz, x, y, z:
      {mag, phase_deg}}}, the transmissibility on the CLI's grid;
    - ``random`` (``psd`` "F1:S1,F2:S2,..." in Hz and g^2/Hz or a file,
      ``axis``, ``range``): ``grms`` {cg | name: {x, y, z}}, ``axis``,
      ``input_grms``, ``range_hz``, and the PSDs ``freq_hz``, ``psd_in``,
      ``psd`` {cg | name: {x, y, z}} (g^2/Hz);
    - ``shock`` (half-sine base pulse along ``axis``: peak ``amplitude``
      in g, ``duration`` in s; ``time`` simulated in s, default the pulse
      + 5 periods of the lowest mode; ``npoints`` time samples, default
      2000; ``zeta`` damping ratio of the shock response spectrum):
      ``peak_accel_g`` and ``peak_rel_disp_m`` {cg | name: {x, y, z}},
      ``axis``, ``pulse`` {amplitude_g, duration_s, shape}, ``srs``
      {zeta, freq_hz, accel_g} (5 to 2000 Hz), plus ``t_s``, the
      sample times.
    """
    model = str(model)
    if analysis == "modal":
        return Result(_isocont.mount_modal(model))
    if analysis == "static":
        a = tuple(float(v) for v in accel)
        if len(a) != 3:
            raise Error("mount static: accel is 3 values (g), not %r" % (accel,))
        return Result(_isocont.mount_static(model, a))
    if analysis == "harmonic":
        axes = {"X": 0, "Y": 1, "Z": 2}
        if str(axis).upper() not in axes:
            raise Error("mount: axis: expected X, Y or Z, got '%s'" % (axis,))
        f0, f1 = _range(range)
        return Result(_isocont.mount_harmonic(model, axes[str(axis).upper()],
                                              f0, f1, int(npoints)))
    if analysis == "random":
        if psd is None:
            raise Error("mount random: psd is needed (\"F1:S1,F2:S2,...\" "
                        "in Hz and g^2/Hz, or a file)")
        axes = {"X": 0, "Y": 1, "Z": 2}
        if str(axis).upper() not in axes:
            raise Error("mount: axis: expected X, Y or Z, got '%s'" % (axis,))
        f0, f1 = _range(range)
        return Result(_isocont.mount_random(model, str(psd),
                                            axes[str(axis).upper()], f0, f1))
    if analysis == "shock":
        axes = {"X": 0, "Y": 1, "Z": 2}
        if str(axis).upper() not in axes:
            raise Error("mount: axis: expected X, Y or Z, got '%s'" % (axis,))
        return Result(_isocont.mount_shock(
            model, axes[str(axis).upper()], float(amplitude), float(duration),
            0.0 if time is None else float(time), float(zeta), int(npoints)))
    raise Error("mount: analysis %r is not in the Python binding (modal, "
                "static, harmonic, random, shock)" % (analysis,))


class Result(dict):
    """A dict with attribute access: the keys of the CLI's JSON."""

    def __getattr__(self, k):
        try:
            return self[k]
        except KeyError:
            raise AttributeError(k) from None


def _interrupt_check(d):
    r = Result(d)
    if r.pop("interrupted", False):
        raise Interrupted(r)
    return r


def _vars_text(vars):
    """Design variables: "Fs:1:40,kv:1e4:3e4" or {"Fs": (1, 40), ...}."""
    if isinstance(vars, str):
        return vars
    if isinstance(vars, dict):
        return ",".join("%s:%r:%r" % (k, float(lo), float(hi))
                        for k, (lo, hi) in vars.items())
    raise Error("vars: 'NAME:LO:HI,...' or a dict NAME -> (LO, HI), not %r"
                % (vars,))


def optimise(model, vars, objective, constraints=(), harmonics=7,
             range=None, algorithm="LN_COBYLA", x0=None, levels=None,
             multistart=1, seed=0, maxeval=0, samples=0, preset=None,
             **settings):
    """Design optimisation (libopt, NLopt), as ``isocont optimise MODEL
    --vars VARS --objective OBJ [--constraint C]...``: ``vars``,
    ``objective`` and ``constraints`` are spelt as the CLI's options
    (doc/methods.md), e.g. ``vars="Fs:1:40"``, ``objective="peak"``.
    ``levels`` is the CLI's ``--Zhat`` list.  Returns a Result with the
    keys of the CLI's JSON (``design``, ``groups``, ``objective``,
    ``peak``, ...) plus ``history`` (``x``, ``objective`` arrays) and the
    optimum's FRF ``Omega``, ``A1``.  Ctrl-C raises Interrupted with the
    best design so far."""
    name, file, text, _ = _model_args(model)
    if text is not None:
        raise Error("optimise: a System from a file (System.from_json)")
    w0, w1 = _range(range)
    cons = [constraints] if isinstance(constraints, str) else list(constraints)
    d = _isocont.optimise(name, file, _settings(preset, settings),
                          _vars_text(vars), str(objective),
                          [str(c) for c in cons], int(harmonics), w0, w1,
                          str(algorithm), x0, levels, int(multistart),
                          int(seed), int(maxeval), int(samples))
    return _interrupt_check(d)


optimize = optimise


def _preset_pairs(model, preset):
    """The NAME=VALUE pairs of a preset of model (as ``models()`` lists)."""
    for m in models():
        if m["name"] == model:
            for p in m["presets"]:
                if p["name"] == preset:
                    out = []
                    for kv in p["settings"].split(","):
                        k, v = kv.split("=")
                        out.append((k, float(v)))
                    return out
            raise Error("%s: unknown preset '%s'" % (model, preset))
    raise Error("unknown model '%s'" % model)


def taylor_map(model="qzs", orders=(3, 5, 7), delta=None, gamma=None,
               xi=None, Zhat=None, harmonics=1, range=None, threads=0,
               preset=None, **settings):
    """Validity map of the Taylor-series models (doc/methods.md), as
    ``isocont taylor-map``: every cell of the axes ``delta``, ``gamma``,
    ``xi``, ``Zhat`` (lists; None: the model's value), the exact peak and
    each order's.  Returns a Result of numpy arrays, one entry per cell
    (``delta``, ``gamma``, ``xi``, ``Zhat``, ``Zhat_cubic``,
    ``exact_Tmax``, ``exact_Omega``; per cell and order ``Tmax``,
    ``Omega``, ``E`` in percent, ``located``, ``unbounded``)."""
    pairs = []
    if preset is not None:
        for p in ([preset] if isinstance(preset, str) else preset):
            pairs += _preset_pairs(model, p)
    for k, v in settings.items():
        _number(k, v)
        pairs.append((k, float(v)))
    w0, w1 = _range(range)

    def axis(a):
        return None if a is None else [float(x) for x in _np.atleast_1d(a)]

    d = _isocont.taylor_map(str(model), [k for k, _ in pairs],
                            [v for _, v in pairs], [int(o) for o in orders],
                            axis(delta), axis(gamma), axis(xi), axis(Zhat),
                            int(harmonics), w0, w1, int(threads))
    return _interrupt_check(d)
