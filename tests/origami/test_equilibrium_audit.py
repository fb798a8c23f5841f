"""equilibrate: the state and status it returns when it fails, and what max_iterations counts."""

import numpy as np
from scipy.sparse.linalg import spsolve

from lasmp.origami import follow_path, patterns
from lasmp.origami.equilibrium import NOT_CONVERGED, equilibrate


def test_an_equilibrium_whose_iterate_passes_a_pole_says_so_and_keeps_its_last_good_state():
    # the Bird folded 0.3 of the way to 170° (linear zone), then equilibrated at ε = 3: Newton's step
    # takes the fold past its pole at 0.  That is no convergence (status 1, as in a path), not a
    # non-finite number (it was status 4), and the state returned is the last good iterate with its
    # own angles (they were the start's: 2.25 rad, for a u whose fold stood at 0.21 rad)
    p = patterns.bird(offset=170.0)  # (its force closes the fold towards θ1)
    model = p.model()
    start = follow_path(model, target=0.3, **p.solver_options)
    eq = equilibrate(model, start.u[-1], 3.0, reference_angles=start.angles[-1])
    assert eq.status == NOT_CONVERGED and not eq.ok
    np.testing.assert_allclose(eq.angles, model.hinge_angles(eq.u, start.angles[-1]), rtol=0, atol=1e-14)
    assert np.all((eq.angles > 0) & (eq.angles < 2 * np.pi))


def test_max_iterations_is_the_number_of_newton_steps_and_the_last_one_is_checked():
    # equilibrate made max_iterations + 1 steps and returned the last one unchecked, counted as max_iterations:
    # max_iterations=0 moved the start.  Now k steps at most, each iterate tested
    p = patterns.beelze()
    model = p.model()
    path = follow_path(model, target=0.5, **p.solver_options)
    u0 = path.u[-1] + 1e-4 * np.abs(path.u[-1]).max() * np.cos(np.arange(model.n_dofs))
    u0[~np.isin(np.arange(model.n_dofs), model.free)] = 0.0
    none = equilibrate(model, u0, 0.5, reference_angles=path.angles[-1], max_iterations=0)
    assert none.status == NOT_CONVERGED and none.iterations == 0
    np.testing.assert_array_equal(none.u, u0)
    one = equilibrate(model, u0, 0.5, reference_angles=path.angles[-1], max_iterations=1)
    st = model.state(u0, 0.5, model.hinge_angles(u0, path.angles[-1]))
    step = spsolve(st.tangent, 0.5 * st.load - st.internal_force)
    assert one.status == NOT_CONVERGED and one.iterations == 1
    np.testing.assert_allclose(one.u[model.free], u0[model.free] + step, rtol=0, atol=1e-12 * np.abs(u0).max())
    done = equilibrate(model, u0, 0.5, reference_angles=path.angles[-1])
    assert done.ok and 2 <= done.iterations <= 6
    again = equilibrate(model, u0, 0.5, reference_angles=path.angles[-1], max_iterations=done.iterations)
    assert again.ok and again.iterations == done.iterations
    np.testing.assert_array_equal(again.u, done.u)
