<?xml version="1.0" encoding="utf-8"?>
<!--
  The pneumatic line of examples/pneumatic_line/pneumatic_line.py as a libcosim system structure: the gas
  FMU of 16 cells (PneumaticLine16, pythonfmu, examples/pneumatic_line/line_gas.py) and the sand cloud of
  16 cells (PneumaticLineCloud, the scene examples/scenes/pneumatic-line.toml), both packaged into
  target/fmu/ (the sources are relative to this file):

      .venv/bin/python examples/pneumatic_line/build.py && cargo xtask scene examples/scenes/pneumatic-line.toml

  libcosim's fixed-step algorithm steps both FMUs over the same communication step, then hands each output
  to the input it is connected to (Jacobi). Each cell's gas velocity feeds the same cell of the cloud; each
  cell's momentum source (the impulse the sand took from that cell's gas over the step, divided by the
  step) feeds the same cell of the gas, held over the next step (explicit coupling, PneumaticLine
  coupling = 1). libcosim sets no Enumeration variable: the cloud keeps its scene's solver.method.
  examples/pneumatic_line/pneumatic_line.py writes a copy of this file next to its results.
-->
<OspSystemStructure xmlns="http://opensimulationplatform.com/MSMI/OSPSystemStructure" version="0.1">
    <StartTime>0.0</StartTime>
    <BaseStepSize>0.0078125</BaseStepSize>
    <Algorithm>fixedStep</Algorithm>
    <Simulators>
        <Simulator name="gas" source="../../target/fmu/PneumaticLine16.fmu">
            <InitialValues>
                <!-- the no-load operating point of the default fan and riser (A dp_fan(A U) = F_wall(U)) -->
                <InitialValue variable="initial_velocity"><Real value="11.668647623766207"/></InitialValue>
                <InitialValue variable="coupling"><Integer value="1"/></InitialValue>
            </InitialValues>
        </Simulator>
        <Simulator name="cloud" source="../../target/fmu/PneumaticLineCloud.fmu"/>
    </Simulators>
    <Connections>
        <VariableConnection>
            <Variable simulator="gas" name="velocity[1]"/>
            <Variable simulator="cloud" name="fluid.velocity[1].z"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="cloud" name="cloud.momentum_source[1].z"/>
            <Variable simulator="gas" name="solids_force[1]"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="gas" name="velocity[2]"/>
            <Variable simulator="cloud" name="fluid.velocity[2].z"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="cloud" name="cloud.momentum_source[2].z"/>
            <Variable simulator="gas" name="solids_force[2]"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="gas" name="velocity[3]"/>
            <Variable simulator="cloud" name="fluid.velocity[3].z"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="cloud" name="cloud.momentum_source[3].z"/>
            <Variable simulator="gas" name="solids_force[3]"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="gas" name="velocity[4]"/>
            <Variable simulator="cloud" name="fluid.velocity[4].z"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="cloud" name="cloud.momentum_source[4].z"/>
            <Variable simulator="gas" name="solids_force[4]"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="gas" name="velocity[5]"/>
            <Variable simulator="cloud" name="fluid.velocity[5].z"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="cloud" name="cloud.momentum_source[5].z"/>
            <Variable simulator="gas" name="solids_force[5]"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="gas" name="velocity[6]"/>
            <Variable simulator="cloud" name="fluid.velocity[6].z"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="cloud" name="cloud.momentum_source[6].z"/>
            <Variable simulator="gas" name="solids_force[6]"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="gas" name="velocity[7]"/>
            <Variable simulator="cloud" name="fluid.velocity[7].z"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="cloud" name="cloud.momentum_source[7].z"/>
            <Variable simulator="gas" name="solids_force[7]"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="gas" name="velocity[8]"/>
            <Variable simulator="cloud" name="fluid.velocity[8].z"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="cloud" name="cloud.momentum_source[8].z"/>
            <Variable simulator="gas" name="solids_force[8]"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="gas" name="velocity[9]"/>
            <Variable simulator="cloud" name="fluid.velocity[9].z"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="cloud" name="cloud.momentum_source[9].z"/>
            <Variable simulator="gas" name="solids_force[9]"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="gas" name="velocity[10]"/>
            <Variable simulator="cloud" name="fluid.velocity[10].z"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="cloud" name="cloud.momentum_source[10].z"/>
            <Variable simulator="gas" name="solids_force[10]"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="gas" name="velocity[11]"/>
            <Variable simulator="cloud" name="fluid.velocity[11].z"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="cloud" name="cloud.momentum_source[11].z"/>
            <Variable simulator="gas" name="solids_force[11]"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="gas" name="velocity[12]"/>
            <Variable simulator="cloud" name="fluid.velocity[12].z"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="cloud" name="cloud.momentum_source[12].z"/>
            <Variable simulator="gas" name="solids_force[12]"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="gas" name="velocity[13]"/>
            <Variable simulator="cloud" name="fluid.velocity[13].z"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="cloud" name="cloud.momentum_source[13].z"/>
            <Variable simulator="gas" name="solids_force[13]"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="gas" name="velocity[14]"/>
            <Variable simulator="cloud" name="fluid.velocity[14].z"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="cloud" name="cloud.momentum_source[14].z"/>
            <Variable simulator="gas" name="solids_force[14]"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="gas" name="velocity[15]"/>
            <Variable simulator="cloud" name="fluid.velocity[15].z"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="cloud" name="cloud.momentum_source[15].z"/>
            <Variable simulator="gas" name="solids_force[15]"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="gas" name="velocity[16]"/>
            <Variable simulator="cloud" name="fluid.velocity[16].z"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="cloud" name="cloud.momentum_source[16].z"/>
            <Variable simulator="gas" name="solids_force[16]"/>
        </VariableConnection>
    </Connections>
</OspSystemStructure>
