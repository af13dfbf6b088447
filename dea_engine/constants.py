"""Named tolerances and limits, in one place (units: mm, N, MPa, rad)."""

#: Default stopping tolerance of the Newton–Raphson iteration, seed eq. 31.
DEFAULT_TOLERANCE = 1e-6

#: Default cap on Newton–Raphson iterations per load case.
DEFAULT_MAX_ITERATIONS = 100

#: An eigenvalue of the scaled tangent stiffness below this fraction of the largest is a
#: direction that no spring resists (e.g. a sphere rotating in a congruent socket).
NULL_STIFFNESS_RATIO = 1e-9

#: Armijo constant of the back-tracking line search on the total energy (eq. 19).
ARMIJO_C = 1e-4

#: The line search gives up after this many halvings of the step.
MAX_LINE_SEARCH_HALVINGS = 40

#: A body that moves further than this many times the model's size without meeting a
#: spring that resists it is taken to be unrestrained: the case is ``unstable``.
UNRESTRAINED_TRAVEL_FACTOR = 1e3

#: Non-linear laws with a barrier (exact eq. 15, log) are defined for strains above -1;
#: a step is kept this far inside that domain.
STRAIN_DOMAIN_MARGIN = 1e-9

#: A result whose compressive strain exceeds this is physically doubtful for cartilage
#: (the seed calls 30–40 % the limit of physiologically reasonable strains); it is
#: reported as a warning, not changed.
LARGE_STRAIN_WARNING = 0.4

#: Requests larger than this many springs are refused (memory: about 0.5 kB a spring).
MAX_SPRINGS = 2_000_000

#: Free bodies at most in one model: the tangent stiffness is a dense matrix of
#: 6 x bodies rows, decomposed each iteration.
MAX_FREE_BODIES = 200

#: Load cases at most in one request.
MAX_CASES = 1000

#: Variants at most in one hip_study (the product of its axes' lengths).
MAX_VARIANTS = 400

#: Members at most in one hip_cohort (a service may admit fewer: DEA_MAX_COHORT_MEMBERS).
MAX_COHORT_MEMBERS = 1000

#: Frames at most in one hip_study, over all its variants (400 whole cycles are 40,400).
MAX_STUDY_FRAMES = 50_000

#: Element layers at most through the FE twin's thickness (``cross_check.layers``): 13
#: resolved h/a = 2.45 to 1.4 % (docs/continuum.md); the unknowns a service admits
#: (DEA_MAX_FE_UNKNOWNS) bound a request long before this does.
MAX_FE_LAYERS = 32
