"""The gas side of examples/pneumatic_line/pneumatic_line.py: a vertical riser of K gas cells as a pythonfmu slave.

``PneumaticLine`` is the riser of ``examples/gas_plant/riser_gas.py`` (length L, diameter D, a fan at the
bottom, Darcy-Weisbach wall friction, the gas column's inertia) divided along its axis into K equal
finite volumes, cell 1 at the bottom (the inlet, z = 0) and cell K at the top (the outlet, z = L), as the
cloud scene's ``[fluid.profile]`` divides its domain. Each cell takes the solids' force on its own gas,
``solids_force[k]`` [N] (the cloud's ``cloud.momentum_source[k].z``, its impulse over the last step
divided by the step; or, for comparison, ``cloud.force_on_fluid[k].z``, the force at the step's end),
and gives its own pressure drop.

The gas is incompressible and the duct's cross-section A constant, so continuity gives one velocity U
for every cell (the output ``velocity[k]`` is the same for every k; it is one output per cell so that
each cell of the cloud takes its own, as a line whose gas varies would give it). The momentum balance of
the whole column is the riser's,

    M dU/dt = A dp_fan(A U) - F_wall(U) + sum_k F_k,        M = rho_g A L,

and that of cell k gives the pressure drop across it (pressures relative to the gas's hydrostatic
pressure, the outlet at 0):

    A (p_in,k - p_out,k) = F_wall(U)/K - F_k + (M/K) dU/dt.

So the drops add up to the fan's rise: sum_k dp_k = dp_fan, the output ``inlet_pressure``. At a steady
state each cell's drop is its share of the wall friction plus the momentum the solids take from its gas.

The per-cell inputs ``solids_coefficient[k]`` [kg/s] (the cloud's ``cloud.force_coefficient[k]``) make
the semi-implicit coupling of RiserGas (``coupling`` = 2) cell by cell: F_k(U) = F_k - C_k (U - U_n). The
explicit coupling (1) holds each F_k over the step: then the impulse the gas receives from the solids
in a step is exactly sum_k F_k h, and a master can account for every newton-second that crosses.

``build.py`` writes one FMU per K (``PneumaticLine<K>.fmu``), each a subclass that sets ``cells``.
"""

from __future__ import annotations

from pythonfmu import Fmi2Causality, Fmi2Variability, Integer, Real
from riser_gas import SEMI_IMPLICIT, RiserGas


class PneumaticLine(RiserGas):
    """A riser's gas in K cells: per-cell solids forces in, per-cell pressure drops out."""

    #: The number of cells K (a subclass per FMU sets it: pythonfmu fixes the variables at build time).
    cells = 16

    description = ("Gas in a vertical riser of K cells: fan curve, Darcy-Weisbach wall friction, gas inertia, "
                   "and the solids' force per cell as a momentum source; the pressure drop of every cell")

    def __init__(self, **kwargs):
        super().__init__(**kwargs)
        self.register_variable(Integer("cells", causality=Fmi2Causality.calculatedParameter,
                                       variability=Fmi2Variability.fixed,
                                       description="Number of cells K, cell 1 at the inlet (z = 0)",
                                       getter=lambda: self.cells, setter=None))
        for k in range(1, self.cells + 1):
            self.register_variable(Real(f"velocity[{k}]", causality=Fmi2Causality.output,
                                        description=f"Gas velocity in cell {k} [m/s] (U: the same in every cell)",
                                        getter=lambda: self.u, setter=None))
            self.register_variable(Real(f"pressure_drop[{k}]", causality=Fmi2Causality.output,
                                        description=f"Pressure drop across cell {k}, inlet face less outlet "
                                                    "face [Pa]", getter=lambda k=k: self.pressure_drop(k),
                                        setter=None))
        self.register_variable(Real("inlet_pressure", causality=Fmi2Causality.output,
                                    description="Pressure at the inlet relative to the outlet and the gas's "
                                                "hydrostatic pressure [Pa]: the sum of the cells' drops",
                                    getter=lambda: sum(self.pressure_drop(k) for k in range(1, self.cells + 1)),
                                    setter=None))
        self.register_variable(Real("momentum", causality=Fmi2Causality.output,
                                    description="Momentum of the gas M U [kg m/s]",
                                    getter=lambda: self.mass * self.u, setter=None))

    def register_particle_inputs(self) -> None:
        for k in range(1, self.cells + 1):
            force, coefficient = f"solids_force[{k}]", f"solids_coefficient[{k}]"
            self.values |= {force: 0.0, coefficient: 0.0}
            self.register_variable(Real(force, causality=Fmi2Causality.input,
                                        description=f"Force of the solids on the gas of cell {k}, along the "
                                                    "riser [N]", **self.accessors(force)))
            self.register_variable(Real(coefficient, causality=Fmi2Causality.input,
                                        description=f"-d(solids_force[{k}])/dU at frozen solids velocities "
                                                    "[kg/s]", **self.accessors(coefficient)))

    def particle_load(self) -> tuple[float, float]:
        v, cells = self.values, range(1, self.cells + 1)
        force = sum(v[f"solids_force[{k}]"] for k in cells)
        coefficient = sum(v[f"solids_coefficient[{k}]"] for k in cells) if v["coupling"] == SEMI_IMPLICIT else 0.0
        return force, coefficient

    def pressure_drop(self, k: int) -> float:
        """Cell k's pressure drop [Pa] for the gas velocity now and the inputs as set now."""
        force, _ = self.particle_load()
        g, _ = self.gas_force(self.u)
        # The column's acceleration times its mass: what the fan, the walls and the solids leave over.
        inertia = g + force
        own = self.values[f"solids_force[{k}]"]
        return (self.wall_force(self.u) / self.cells - own + inertia / self.cells) / self.area
