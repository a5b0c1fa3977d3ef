"""The cases of the run-time-against-error driver: for each, the tutorial it
starts from (or a "folder" of the repository), how its run is set up, the metrics (caseMetrics KIND, the same
functions the validation tests assert on), which of them are errors to plot
and the targets they must meet, and the grids of settings it is run over.

A grid is a list of (label, changes) pairs: the changes from the settings
the grid is made around (keys: spacing, precision, solver, preconditioner,
tolerance, collision, viscosity, surface, kernel, laplacian, gradient,
shifting, source, laplacianModel, numberDensityRadius, gradientRadius,
surfacePressure, operator, collisionType, collisionDistance),
and the label
that names the point in the plots. "precision" is ignored on the cpu
reference, which is always double. A case's "around" are the settings its
tutorial had when its grid was first run, before the tutorial's defaults were
taken from the grid's front: changing a tutorial changes neither its grid nor
its CSV.
"""


def radii(r, **changes):
    """All three radii at r (in spacings), with other changes."""
    return {"numberDensityRadius": r, "gradientRadius": r, "laplacian": r, **changes}


def one_at_a_time(spacings, tolerances, extra=()):
    """The settings the grid is made around, then each setting changed alone."""
    grid = [("old default", {})]
    grid += [(f"spacing {s:g}", {"spacing": s}) for s in spacings]
    grid += [(f"tolerance {t:g}", {"tolerance": t}) for t in tolerances]
    grid += [
        ("single", {"precision": "single"}),
        ("other solver", {"solver": "other"}),
        ("no collision", {"collision": False}),
        ("no viscosity", {"viscosity": False}),
        ("other surface", {"surface": "other"}),
        ("original kernel", {"kernel": "original"}),
        ("laplacian 2.1", {"laplacian": 2.1}),
    ]
    return grid + SCHEMES + KHAYYER_GOTOH + RADII + list(extra)


# The schemes of issue 11, each alone and together (also a grid of their own, so that they can be run without
# running the rest again).
SCHEMES = [
    ("corrected gradient", {"gradient": "corrected"}),
    ("shifting", {"shifting": "fickian"}),
    ("corrected, shifting", {"gradient": "corrected", "shifting": "fickian"}),
]
# Issue 11's Laplacian and sources of Khayyer & Gotoh, alone and with the schemes above (grid "khayyerGotoh").
KHAYYER_GOTOH = [
    ("higher-order Laplacian", {"laplacianModel": "higherOrder"}),
    ("HS source", {"source": "higherOrder"}),
    ("HS + ECS source", {"source": "errorCompensating"}),
    ("corrected, shifting, HL", {"gradient": "corrected", "shifting": "fickian", "laplacianModel": "higherOrder"}),
]


def seed_schemes(**case):
    """The seed's models with Jacobi, as every tutorial had them, and the case's own settings."""
    return {"preconditioner": "Jacobi", "collision": True, "surface": "asymmetry", "kernel": "improved",
            "laplacian": 3.1, "numberDensityRadius": 2.1, "gradientRadius": 2.1, "viscosity": True,
            "surfacePressure": "zero", **case}


# Issue 14's multigrid preconditioner beside Jacobi, at the tutorial's own settings and with both solvers
# ("other solver": CG where the case's is BiCGSTAB and the other way round).
def multigrid(label, tutorial):
    return [(label, tutorial), (label + ", multigrid", {**tutorial, "preconditioner": "multigrid"}),
            (label + ", multigrid, other solver", {**tutorial, "preconditioner": "multigrid", "solver": "other"})]


# The tutorial's default since issue 10 with the corrected gradient and shifting.
HYDROSTATIC_DEFAULT_CORRECTED = ("laplacian 2.1, tolerance 1e-4, corrected, shifting",
                                 {"laplacian": 2.1, "tolerance": 1e-4, "gradient": "corrected", "shifting": "fickian"})
# The number-density and gradient radii widened to the Laplacian's 3.5 spacings, which keeps a free sloshing wave
# alive (tutorials/freeSloshing2D) and cuts the spurious speeds of still water by a third (grid "radii").
RADII = [
    ("radii 3.5", radii(3.5)),
    ("radii 3.5, tolerance 1e-4", radii(3.5, tolerance=1e-4)),
    ("radii 3.5, tolerance 1e-4, corrected, shifting",
     radii(3.5, tolerance=1e-4, gradient="corrected", shifting="fickian")),
]



def regularisation(label, tutorial):
    """Issue 11's particle regularisations on the tutorial's settings: the restitution collision it has,
    dynamic stabilisation in its place (Tsuruta et al. 2013, formulas/Collision.h) at two distances, and
    shifting (formulas/Shifting.h)."""
    ds = {"collisionType": "dynamicStabilization"}
    return [(label, tutorial),
            (label + ", DS 0.8", {**tutorial, **ds, "collisionDistance": 0.8}),
            (label + ", DS 0.9", {**tutorial, **ds, "collisionDistance": 0.9}),
            (label + ", shifting", {**tutorial, "shifting": "fickian"})]


# The seed's sloshing tank (tutorials/sloshing3D): the wall probes' pressure history of each point against its
# "reference", the same settings in double on the same device (issue 10's "P history, single against double";
# caseMetrics pressureHistory), to 1.8 s, past the first impact on the left wall (~1.4 s). The reference is run
# first and the "double" point is it.
SLOSHING_HISTORY = {
    "tutorial": "sloshing3D",
    "metrics": "pressureHistory",
    # Every point against one run: double, CG + multigrid to 1e-6. So a looser tolerance or another preconditioner
    # shows what it changes in the history, not only what single precision changes beside it. The grid is made
    # around that solve ("single" is single precision alone), not the tutorial's (1e-3, which this front picked).
    "reference": {"precision": "double", "solver": "CG", "preconditioner": "multigrid", "tolerance": 1e-6},
    "around": {"tolerance": 1e-6},
    "endTime": 1.8,
    "controlDict": ["writeInterval 0.9;", "purgeWrite 1;"],
    "errors": ["pressureHistoryRMS", "pressurePeakError"],
    # Issue 11's 10 % for a wall pressure's peak, and for the history's RMS difference from the double run. Single
    # precision's own realisation of the impacts differs by ~5 % (RESULTS.md, "single against double").
    "targets": {"pressureHistoryRMS": 0.1, "pressurePeakError": 0.1},
}
SLOSHING_HISTORY_GRID = [
    ("single", {}),
    ("double", {"precision": "double"}),
    ("single, tolerance 1e-4", {"tolerance": 1e-4}),
    ("single, tolerance 1e-3", {"tolerance": 1e-3}),
    ("single, Jacobi", {"preconditioner": "Jacobi"}),
]


# The free first mode's run and metrics (caseMetrics freeSloshing), five periods: its frequency against the linear
# theory's and the swing it keeps over four periods, with issue 13's targets (the frequency within 1 %, half the swing
# kept).
FREE_SLOSHING = {
    "metrics": "freeSloshing",
    "endTime": 7.1,
    "controlDict": ["startFrom startTime;", "writeInterval 1000;"],
    "errors": ["frequencyError", "amplitudeLost"],
    "targets": {"frequencyError": 0.01, "amplitudeLost": 0.5},
}


CASES = {
    # Still water 0.2 m deep (validation: HydrostaticTank2D.ProbesGiveTheHydrostaticPressure).
    "hydrostaticTank2D": {
        "tutorial": "hydrostaticTank2D",
        "around": seed_schemes(spacing=0.005, precision="double", solver="CG", tolerance=1e-8),
        "metrics": "hydrostatic",
        "endTime": 0.5,
        "controlDict": ["startFrom startTime;"],
        "errors": ["pressureError", "pressureNoise", "spuriousSpeedRatio"],
        # The validation test's bounds: probes within 3 %, speed below 0.2 m/s (0.14 sqrt(g h)).
        "targets": {"pressureError": 0.03, "spuriousSpeedRatio": 0.2 / (9.81 * 0.2) ** 0.5},
        "grids": {
            "full": one_at_a_time([0.01, 0.0025], [1e-3, 1e-4, 1e-5, 1e-6], extra=[
                # The two that paid for themselves alone, together.
                ("laplacian 2.1, tolerance 1e-4", {"laplacian": 2.1, "tolerance": 1e-4}),
                HYDROSTATIC_DEFAULT_CORRECTED,
            ]),
            "schemes": SCHEMES + [HYDROSTATIC_DEFAULT_CORRECTED],
            "khayyerGotoh": KHAYYER_GOTOH,
            # With the old default and the tutorial's, for a machine the grid has not run on.
            "radii": [("old default", {}), ("laplacian 2.1, tolerance 1e-4", {"laplacian": 2.1, "tolerance": 1e-4})]
            + RADII,
            # p = 0 at the water's top instead of the surface particles' centres (formulas/SurfacePressure.h).
            "surfacePressure": [("old default", {}), ("extrapolated surface", {"surfacePressure": "extrapolated"}),
                                ("radii 3.5, tolerance 1e-4", radii(3.5, tolerance=1e-4)),
                                ("radii 3.5, tolerance 1e-4, extrapolated surface",
                                 radii(3.5, tolerance=1e-4, surfacePressure="extrapolated"))],
            # The driver's own test: two cheap points, a few hundred steps.
            "smoke": [("spacing 0.01", {"spacing": 0.01}),
                      ("spacing 0.01, tolerance 1e-4", {"spacing": 0.01, "tolerance": 1e-4})],
            # Issue 14's matrix-free products beside the CSR ones, on the OpenCL devices.
            "operator": [("old default", {}), ("matrix-free", {"operator": "matrixFree"})],
            "multigrid": multigrid("radii 3.5, tolerance 1e-4, extrapolated surface",
                                   radii(3.5, tolerance=1e-4, surfacePressure="extrapolated")),
            "regularisation": regularisation("radii 3.5, tolerance 1e-4, extrapolated surface",
                                             radii(3.5, tolerance=1e-4, surfacePressure="extrapolated")),
        },
        "smokeEndTime": 0.12,
        # What the smoke run must give, so that a broken metric fails it.
        "smokeBounds": {"pressureError": 0.1, "pressureNoise": 0.2, "spuriousSpeedRatio": 0.5},
    },
    # Koshizuka & Oka's column collapse against Martin & Moyce (validation: DamBreak2D.FollowsMartinAndMoyce...).
    "damBreak2D": {
        "tutorial": "damBreak2D",
        "around": seed_schemes(spacing=0.00365, precision="double", solver="BiCGSTAB", tolerance=1e-8),
        "metrics": "damBreak2D",
        "endTime": 0.3,
        "controlDict": ["writeInterval 0.005;"],
        "errors": ["frontRMS", "frontRMSDelayed", "heightRMS"],
        # The validation test's bounds.
        "targets": {"frontRMS": 0.45, "frontRMSDelayed": 0.1, "heightRMS": 0.08},
        "grids": {
            "full": one_at_a_time([0.146 / 30, 0.146 / 60], [1e-3, 1e-4, 1e-5, 1e-6]),
            "schemes": SCHEMES,
            "khayyerGotoh": KHAYYER_GOTOH,
            # With the old default and the tutorial's (tolerance 1e-3), for a machine the grid has not run on.
            "radii": [("old default", {}), ("tolerance 0.001", {"tolerance": 1e-3})] + RADII
            + [("radii 3.5, tolerance 1e-3", radii(3.5, tolerance=1e-3))],
            "surfacePressure": [("old default", {}), ("extrapolated surface", {"surfacePressure": "extrapolated"}),
                                ("radii 3.5, tolerance 1e-3", radii(3.5, tolerance=1e-3)),
                                ("radii 3.5, tolerance 1e-3, extrapolated surface",
                                 radii(3.5, tolerance=1e-3, surfacePressure="extrapolated"))],
            "multigrid": multigrid("radii 3.5, HS, tolerance 1e-3", radii(3.5, tolerance=1e-3, source="higherOrder")),
            "regularisation": regularisation("radii 3.5, HS, tolerance 1e-3",
                                             radii(3.5, tolerance=1e-3, source="higherOrder")),
        },
    },
    # The first mode of a free sloshing wave, five periods (validation: FreeSloshing2D.TheFirstModeHas...):
    # the tutorial's own settings (radii 3.5 l0, CG + Jacobi 1e-6, adaptive step at maxCo 0.2) are the grid's
    # "around"; its frequency against the linear theory's and the swing it keeps over four periods.
    "freeSloshing2D": {
        "tutorial": "freeSloshing2D",
        **FREE_SLOSHING,
        "grids": {
            "full": [
                ("old default", {}),
                ("spacing 0.01", {"spacing": 0.01}),
                ("spacing 0.0075", {"spacing": 0.0075}),
                ("tolerance 1e-4", {"tolerance": 1e-4}),
                ("tolerance 1e-8", {"tolerance": 1e-8}),
                ("single", {"precision": "single"}),
                ("multigrid", {"preconditioner": "multigrid"}),
                ("no collision", {"collision": False}),
            ] + regularisation("tutorial", {})[1:] + [
                ("HS source", {"source": "higherOrder"}),
                ("extrapolated surface", {"surfacePressure": "extrapolated"}),
                # The tutorial holds gamma at its value of a 2e-3 s step since 2026-12-25 (0.0025 at its 1e-3 s;
                # the CSV's "referenceDeltaT 2e-3" rows); its rows before ("old default" there) had gamma 0.01 alone.
                ("gamma 0.01 alone", {"referenceDeltaT": 0.0}),
            ],
            # The two cheaper solves beside the tutorial's, for another backend's realisation.
            "solver": [("old default", {}), ("tolerance 1e-4", {"tolerance": 1e-4}),
                       ("multigrid", {"preconditioner": "multigrid"})],
        },
    },
    # The free first mode in the seed's closed 3D tank (tutorials/freeSloshing3D), the 2D case's metrics and targets,
    # at the tutorial's -coarse l0 = 0.01 m (141,360 particles: a GPU in minutes a point; the seed's 0.005 m is for a
    # grid of its own). "coarse" is this 2-core machine's, at 0.02 m.
    "freeSloshing3D": {
        "tutorial": "freeSloshing3D",
        "around": {"spacing": 0.01},
        **FREE_SLOSHING,
        "grids": {
            # In the order they matter, for a GPU call that may end before the grid does: the density term held at
            # a 2e-3 s step as in freeSloshing2D (issue 13), the cheaper solve, and double.
            "full": [
                ("old default", {}),
                ("referenceDeltaT 2e-3", {"referenceDeltaT": 2e-3}),
                ("tolerance 1e-3", {"tolerance": 1e-3}),
                ("double", {"precision": "double"}),
            ],
            "coarse": [
                ("spacing 0.02", {"spacing": 0.02}),
                ("spacing 0.02, referenceDeltaT 2e-3", {"spacing": 0.02, "referenceDeltaT": 2e-3}),
            ],
        },
    },
    # The seed's sloshing tank (tutorials/sloshing3D, for a GPU; SLOSHING_HISTORY): each run of a grid takes
    # ~5 minutes of an H100 (12,000 steps at ~25 ms), so a grid a call.
    "sloshing3D": {**SLOSHING_HISTORY, "grids": {
        "precision": SLOSHING_HISTORY_GRID[:2],
        "solver": SLOSHING_HISTORY_GRID[2:],
    }},
    # The same at l0 = 0.02 m (32,664 particles, dt 6e-4 s): this 2-core machine's version of it.
    "sloshing3DCoarse": {
        **SLOSHING_HISTORY,
        "around": {**SLOSHING_HISTORY["around"], "spacing": 0.02, "deltaT": 6e-4},
        "grids": {
            "precision": SLOSHING_HISTORY_GRID,
            # The driver's own test of a case with a reference run, on an OpenCL device: 20 steps.
            "smoke": SLOSHING_HISTORY_GRID[:2],
        },
        "smokeEndTime": 0.012,
        # Single against double over 20 steps differ by ~2e-5 of the peak: a broken comparison (NaN, or the
        # runs' probes mixed up) fails these.
        "smokeBounds": {"pressureHistoryRMS": 0.001, "pressurePeakError": 0.001},
    },
    # Issue 11's pressure flip: the seed's tank in 2D at l0 = 0.01 m and the seed's dt (the stability map's case), to
    # 1 s, with the validation test ResonantTank2D's probe inside the water, sampled every step (caseMetrics
    # pressureFlip, after 0.5 s). With the gradient over 2.1 l0 against the Laplacian's 3.5 it is 0 in a sixth of
    # the steps and about twice its value in others (RESULTS.md, "the seed's tank at its resolution for 10 s").
    "resonantTank2D": {
        "folder": "tests/benchmarks/stability/resonantTank2D",
        "metrics": "pressureFlip",
        "endTime": 1.0,
        "controlDict": ["writeInterval 1;", "functions { inside { type probes; fields (p); "
                        "probeLocations ((0.3 0.05 0)); motion tankMotion; } }"],
        "errors": ["zeroSamples", "pressureSwing", "pressureNoise"],
        # The validation test's bounds: fewer than 2 % zero samples, std/mean below 0.4, the swing below 0.5.
        "targets": {"zeroSamples": 0.02, "pressureNoise": 0.4, "pressureSwing": 0.5},
        "grids": {
            "radii": [
                ("the seed's radii", {}),
                ("gradient, Laplacian 3.5", {"gradientRadius": 3.5}),
                ("all 3.5", {"numberDensityRadius": 3.5, "gradientRadius": 3.5}),
                ("all 2.1", {"laplacian": 2.1}),
                ("gradient, Laplacian 3.1", {"gradientRadius": 3.1, "laplacian": 3.1}),
                ("single", {"precision": "single"}),
                ("gradient, Laplacian 3.5, single", {"gradientRadius": 3.5, "precision": "single"}),
                ("surface numberDensity", {"surface": "other"}),
                ("the HS source", {"source": "higherOrder"}),
            ],
            # The flip against the step: the mixed source's density term, gamma rho/dt^2, grows as dt shrinks, and
            # referenceDeltaT holds it at its value at that step (formulas/PressureSource.h, mps_mixed_gamma).
            "timeStep": [
                ("gradient, Laplacian 3.5", {"gradientRadius": 3.5}),
                ("gradient, Laplacian 3.5, dt 3e-4", {"gradientRadius": 3.5, "deltaT": 3e-4}),
                ("gradient, Laplacian 3.5, dt 7.5e-5", {"gradientRadius": 3.5, "deltaT": 7.5e-5}),
                ("gradient, Laplacian 3.5, dt 7.5e-5, referenceDeltaT 1.5e-4",
                 {"gradientRadius": 3.5, "deltaT": 7.5e-5, "referenceDeltaT": 1.5e-4}),
                ("gradient, Laplacian 3.5, dt 5e-5", {"gradientRadius": 3.5, "deltaT": 5e-5}),
                ("gradient, Laplacian 3.5, dt 5e-5, referenceDeltaT 1.5e-4",
                 {"gradientRadius": 3.5, "deltaT": 5e-5, "referenceDeltaT": 1.5e-4}),
                ("the seed's radii, dt 3e-4", {"deltaT": 3e-4}),
                ("the seed's radii, dt 7.5e-5", {"deltaT": 7.5e-5}),
                ("the seed's radii, referenceDeltaT 3e-4", {"referenceDeltaT": 3e-4}),
            ],
        },
    },
    # SPHERIC Test 2 (Kleefsman et al. 2005): P1 on the box, H2 and H4, to 0.65 s (0.2 s past the impact).
    "damBreak3D": {
        "tutorial": "damBreak3D",
        "around": seed_schemes(spacing=0.0125, precision="single", solver="CG", tolerance=1e-6),
        "metrics": "spheric2",
        "endTime": 0.65,
        "controlDict": ["writeInterval 0.05;", "purgeWrite 1;"],
        "errors": ["p1PeakError", "p1MeanError", "h2RMS", "h4RMS"],
        # Issue 11's targets for P1: within 10 % of the measured peak and mean.
        "targets": {"p1PeakError": 0.1, "p1MeanError": 0.1},
        "grids": {
            # In the order they matter, for a GPU call that may end before the grid does.
            "full": [
                ("old default", {}),
                ("tolerance 1e-4", {"tolerance": 1e-4}),
                ("tolerance 1e-3", {"tolerance": 1e-3}),
                ("spacing 0.02", {"spacing": 0.02}),
                ("no collision", {"collision": False}),
                ("other solver", {"solver": "other"}),
                ("double", {"precision": "double"}),
                ("tolerance 1e-8", {"tolerance": 1e-8}),
                ("spacing 0.01", {"spacing": 0.01}),
                ("corrected, shifting", {"gradient": "corrected", "shifting": "fickian"}),
                # Issue 14: the products without the stored matrix (the same sums, another cost).
                ("matrix-free", {"operator": "matrixFree"}),
                ("spacing 0.02, matrix-free", {"spacing": 0.02, "operator": "matrixFree"}),
            ],
        },
    },
}
