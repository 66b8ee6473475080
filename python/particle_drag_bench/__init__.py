"""The work-precision study of the ParticleDrag integrators against scipy's ``solve_ivp``.

A benchmark, not a test: it prints and writes numbers; nothing passes or fails. Run it with
``scripts/bench`` (``--quick`` for a smoke run); ``benches/work_precision.py`` is the entry point.

Steps (all outputs under ``target/bench/``), one module each:

1. ``scenes``: the scenes of ``benches/scenes.json``, their co-simulation with ``solve_ivp``,
   the error measure and the references. For every scene the trajectory at the communication
   points t_k = k*comm_step, k = 0..N, restarting the integration at every t_k with the fluid
   velocity u_f(t_k) held over [t_k, t_{k+1}] (what an FMI co-simulation master such as fmpy
   does; a scene with ``input_derivatives`` also gets du_f/dt(t_k), and the fluid velocity then
   varies linearly over the step, as with fmi2SetRealInputDerivatives). Written to
   ``reference/<scene>.csv`` (``t,x,y,z,vx,vy,vz``, repr floats) and checked against a second
   scipy method (and, on stiff scenes, a closed form).
2. ``runs``: the rows of the study (one per run) and their CSV format, and the Rust runs:
   ``cargo bench --bench work_precision -- target/bench/reference target/bench/rust_runs.csv``
   (plus ``--quick`` in quick mode). If it fails or writes no CSV, that is reported and the run
   goes on with the scipy rows only.
3. ``peers``: scipy RK45, DOP853, LSODA and Radau over rtol = 1e-3 .. 1e-12, atol = rtol * scale,
   with the same restarts and the same error measure as the Rust rows.
4. ``analysis``: each method's work-precision curve, the cheapest method at an error and its
   ratio to the next, the speed-up over velocity_verlet (``speedup_vs_lammps``) and the
   exponential-Rosenbrock goals: the numbers docs/integrators.md quotes.
5. ``report``: ``work_precision.csv`` (all rows plus ``speedup_vs_lammps``),
   ``work_precision.png`` (and, on a full run, ``docs/work_precision.png``: one log-log panel per
   scene) and ``summary.md`` (cheapest method per scene and error level, and the goals).

``main`` runs the steps in this order. The reference model itself is the shared package
``particle_drag_reference`` (also used by the tests).

Error of a run (identical to the Rust bench): with P = max_k |x_ref,k|_inf and
V = max_k |v_ref,k|_inf,

    error = max_{k >= 1} max(|x_k - x_ref,k|_inf / P, |v_k - v_ref,k|_inf / V).

Cost of a run: wall-clock seconds per simulated second, seconds_per_step / comm_step.
"""
