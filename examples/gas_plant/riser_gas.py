"""The gas side of examples/coupled_riser.py: a vertical riser's gas column as a pythonfmu slave.

``RiserGas`` (``examples/gas_plant/build.py`` packages it as ``target/fmu/RiserGas.fmu``) is one
lumped momentum balance of the gas in a duct of length L and diameter D (cross-section A = pi D^2/4),
driven by a fan and braked by wall friction and by the particles:

    M dU/dt = A dp_fan(Q) - F_wall(U) + F_p,      M = rho_g A L (the gas mass),  Q = A U
    dp_fan(Q) = dp0 (1 - Q|Q|/Q_max^2)            (a quadratic fan curve, Q_max its free delivery; continued
                                                   monotonically to reverse flow, Q < 0, which the fan resists)
    F_wall(U) = A f (L/D) rho_g U|U| / 2          (Darcy-Weisbach with a constant friction factor f)

Pressures are relative to the hydrostatic pressure of the gas (the gas column's weight is carried by the
ambient pressure difference between the riser's open ends), and the gas is incompressible (one velocity
for the whole duct). F_p [N] is the input ``force_on_fluid``: the force the particles put on the gas
(the cloud FMU's ``cloud.force_on_fluid.z``; negative when the gas carries solids upward).

Coupling (parameter ``coupling``):

* 1 = explicit: F_p is held at its input value over the communication step.
* 2 = semi-implicit: F_p(U) = F_n - C (U - U_n), with C [kg/s] the input ``force_coefficient`` (the
  cloud's d(force on gas)/d(fluid velocity) with the particle velocities frozen) and U_n the gas velocity
  at the start of the step. The particles' drag on the gas then damps the gas within the step instead of
  kicking it with a force from the step before; the stiff linear part C/M is integrated exactly.

Inside a step the gas ODE dU/dt = f(U) is integrated by exponential Rosenbrock-Euler sub-steps
U <- U + h phi1(h J) f(U), phi1(z) = expm1(z)/z, J = f'(U): second order, exact for the linear part
(and so stable for any C h/M), their size controlled by step doubling to the parameter ``tolerance``.

Plain Python floats and ``math`` only: the FMU runs this file in the Python of the process that loads it.
"""

from __future__ import annotations

import math

from pythonfmu import Fmi2Causality, Fmi2Slave, Fmi2Variability, Integer, Real
from pythonfmu.enums import Fmi2Status

EXPLICIT, SEMI_IMPLICIT = 1, 2


def phi1(z: float) -> float:
    """(e^z - 1)/z, with its limit 1 at z = 0."""
    return math.expm1(z) / z if abs(z) > 1e-12 else 1.0 + 0.5 * z


class RiserGas(Fmi2Slave):
    """Gas column of a riser: fan curve, wall friction, gas inertia and the particles' force."""

    author = "particle-drag-fmu"
    description = ("Gas in a vertical riser: fan curve, Darcy-Weisbach wall friction, gas inertia, and the "
                   "particles' force as a momentum source (explicit or semi-implicit coupling)")

    def __init__(self, **kwargs):
        super().__init__(**kwargs)
        self.values = {
            "length": 10.0,  # m
            "diameter": 0.1,  # m
            "gas_density": 1.2,  # kg/m3
            "friction_factor": 0.02,  # Darcy, 1
            "fan.dp0": 3000.0,  # Pa, pressure rise at zero flow
            "fan.q_max": 0.25 * math.pi * 0.1**2 * 12.0,  # m3/s, free delivery (12 m/s in the duct)
            "initial_velocity": 0.0,  # m/s
            "coupling": SEMI_IMPLICIT,
            "tolerance": 1e-10,
        }
        self.u = 0.0
        self.substep = 1e-3  # s, the first sub-step size; then the controller's
        self.steps = 0
        parameter = {"causality": Fmi2Causality.parameter, "variability": Fmi2Variability.fixed}
        described = {
            "length": "Riser length L [m]",
            "diameter": "Riser diameter D [m]; cross-section A = pi D^2/4",
            "gas_density": "Gas density rho_g [kg/m3] (as the cloud's fluid.density)",
            "friction_factor": "Darcy friction factor f [1]: F_wall = A f (L/D) rho_g U|U|/2",
            "fan.dp0": "Fan pressure rise at zero flow dp0 [Pa]: dp_fan = dp0 (1 - Q|Q|/q_max^2)",
            "fan.q_max": "Fan free delivery q_max [m3/s]",
            "initial_velocity": "Gas velocity at the start [m/s]",
        }
        for name, text in described.items():
            self.register_variable(Real(name, description=text, **parameter, **self.accessors(name)))
        self.register_variable(Integer("coupling", description="1 = explicit (force held over the step), "
                                       "2 = semi-implicit (F_p(U) = F_n - C (U - U_n), implicit)",
                                       **parameter, **self.accessors("coupling")))
        self.register_variable(Real("tolerance", description="Relative tolerance of the sub-steps inside a "
                                    "communication step [1]", **parameter, **self.accessors("tolerance")))
        self.register_particle_inputs()
        outputs = {
            "velocity": ("Gas velocity U [m/s]", lambda: self.u),
            "volume_flow": ("Volume flow Q = A U [m3/s]", lambda: self.area * self.u),
            "fan_pressure": ("Fan pressure rise dp_fan(Q) [Pa]", lambda: self.fan_pressure(self.u)),
            "wall_force": ("Wall friction force F_wall(U) [N]", lambda: self.wall_force(self.u)),
            "gas_mass": ("Gas mass M = rho_g A L [kg]", lambda: self.mass),
        }
        self.register_variable(Integer("substeps", causality=Fmi2Causality.output,
                                       variability=Fmi2Variability.discrete,
                                       description="Sub-steps accepted in the last communication step",
                                       getter=lambda: self.steps, setter=None))
        for name, (text, getter) in outputs.items():
            self.register_variable(Real(name, causality=Fmi2Causality.output, description=text, getter=getter,
                                        setter=None))

    def register_particle_inputs(self) -> None:
        """The particles' force on the gas and its coefficient, one input each (a gas model of several
        cells registers one of each per cell, and sums them in ``particle_load``)."""
        self.values |= {"force_on_fluid": 0.0, "force_coefficient": 0.0}  # N, kg/s
        self.register_variable(Real("force_on_fluid", causality=Fmi2Causality.input,
                                    description="Force of the particles on the gas, along the riser [N]",
                                    **self.accessors("force_on_fluid")))
        self.register_variable(Real("force_coefficient", causality=Fmi2Causality.input,
                                    description="-d(force_on_fluid)/dU at frozen particle velocities [kg/s]",
                                    **self.accessors("force_coefficient")))

    def particle_load(self) -> tuple[float, float]:
        """The particles' force on the whole gas column F_p [N] and its coefficient C [kg/s], held over
        the step (C = 0 in the explicit coupling)."""
        v = self.values
        return v["force_on_fluid"], (v["force_coefficient"] if v["coupling"] == SEMI_IMPLICIT else 0.0)

    def accessors(self, name: str) -> dict:
        def setter(value, name=name):
            self.values[name] = value
            if name == "initial_velocity":
                # The output during initialization mode is the initial velocity already, so that a
                # master's initial transfer hands the cloud the gas's start value.
                self.u = float(value)

        return {"getter": lambda: self.values[name], "setter": setter}

    # -- the model ---------------------------------------------------------------------------

    @property
    def area(self) -> float:
        return 0.25 * math.pi * self.values["diameter"] ** 2

    @property
    def mass(self) -> float:
        return self.values["gas_density"] * self.area * self.values["length"]

    def fan_pressure(self, u: float) -> float:
        q = self.area * u / self.values["fan.q_max"]
        return self.values["fan.dp0"] * (1.0 - q * abs(q))

    def wall_force(self, u: float) -> float:
        v = self.values
        return self.area * v["friction_factor"] * v["length"] / v["diameter"] * 0.5 * v["gas_density"] * u * abs(u)

    def gas_force(self, u: float) -> tuple[float, float]:
        """G(U) = A dp_fan(A U) - F_wall(U) [N] and dG/dU [kg/s]."""
        v = self.values
        a = self.area
        k_fan = v["fan.dp0"] * (a / v["fan.q_max"]) ** 2
        k_wall = a * v["friction_factor"] * v["length"] / v["diameter"] * 0.5 * v["gas_density"]
        g = a * (v["fan.dp0"] - k_fan * u * abs(u)) - k_wall * u * abs(u)
        dg = -2.0 * (a * k_fan + k_wall) * abs(u)
        return g, dg

    def advance(self, u0: float, h: float) -> float:
        """The gas velocity after a communication step h from u0, with the inputs held.

        Sub-steps of exponential Rosenbrock-Euler, each checked against two half steps (the difference / 3
        estimates the error of the second-order pair) and extrapolated (third order); the sub-step size is
        controlled to ``tolerance`` x (|U| + q_max/A) and carried over to the next communication step.
        """
        v = self.values
        m = self.mass
        f_p, c = self.particle_load()
        scale = v["tolerance"] * v["fan.q_max"] / self.area

        def rosenbrock_euler(u: float, dt: float) -> float:
            g, dg = self.gas_force(u)
            return u + dt * phi1(dt * (dg - c) / m) * (g + f_p - c * (u - u0)) / m

        u, t, dt, steps = u0, 0.0, self.substep, 0
        while t < h:
            remaining = h - t
            trial = min(dt, remaining)
            one = rosenbrock_euler(u, trial)
            two = rosenbrock_euler(rosenbrock_euler(u, 0.5 * trial), 0.5 * trial)
            if not (math.isfinite(one) and math.isfinite(two)):  # overflow: a far too long sub-step
                if trial <= 1e-12 * h:
                    return math.nan
                dt = 0.2 * trial
                continue
            error = abs(two - one) / 3.0
            bound = v["tolerance"] * abs(u) + scale
            factor = 4.0 if error == 0.0 else min(4.0, max(0.2, 0.9 * (bound / error) ** (1.0 / 3.0)))
            if error <= bound or trial <= 1e-9 * h:
                u = two + (two - one) / 3.0
                t = h if trial == remaining else t + trial
                steps += 1
            if trial < remaining or error > bound:
                dt = trial * factor
        self.substep, self.steps = dt, steps
        return u

    # -- FMI -----------------------------------------------------------------------------

    def exit_initialization_mode(self):
        self.u = float(self.values["initial_velocity"])
        self.substep = 1e-3

    def do_step(self, current_time: float, step_size: float) -> bool:
        if self.values["coupling"] not in (EXPLICIT, SEMI_IMPLICIT):
            self.log(f"coupling = {self.values['coupling']}: must be 1 (explicit) or 2 (semi-implicit)",
                     Fmi2Status.error)
            return False
        u = self.advance(self.u, step_size)
        if not math.isfinite(u):
            self.log(f"do_step at t = {current_time}: the gas velocity is not finite", Fmi2Status.error)
            return False
        self.u = u
        return True
