<?xml version="1.0" encoding="utf-8"?>
<!--
  The coupled riser of examples/coupled_riser.py as a libcosim system structure: the gas FMU (RiserGas,
  pythonfmu, examples/gas_plant/riser_gas.py) and the particle cloud (CoupledRiserCloud, the scene
  examples/scenes/coupled-riser.toml), both packaged into target/fmu/ (the sources are relative to this file):

      python examples/gas_plant/build.py && cargo xtask scene examples/scenes/coupled-riser.toml

  libcosim's fixed-step algorithm steps both FMUs over the same communication step, then hands each output
  to the input it is connected to (Jacobi). The gas velocity feeds the particles; the particles' force on the
  gas and its coefficient feed the gas (semi-implicit coupling, RiserGas coupling = 2). examples/coupled_riser.py
  writes a copy of this file next to its results with the run's step, loading, coupling and FMU paths.
-->
<OspSystemStructure xmlns="http://opensimulationplatform.com/MSMI/OSPSystemStructure" version="0.1">
    <StartTime>0.0</StartTime>
    <BaseStepSize>0.01</BaseStepSize>
    <Algorithm>fixedStep</Algorithm>
    <Simulators>
        <Simulator name="gas" source="../../target/fmu/RiserGas.fmu">
            <InitialValues>
                <!-- the no-load operating point of the default fan and riser (A dp_fan(A U) = F_wall(U)) -->
                <InitialValue variable="initial_velocity"><Real value="11.668647623766207"/></InitialValue>
                <InitialValue variable="coupling"><Integer value="2"/></InitialValue>
            </InitialValues>
        </Simulator>
        <Simulator name="cloud" source="../../target/fmu/CoupledRiserCloud.fmu"/>
    </Simulators>
    <Connections>
        <VariableConnection>
            <Variable simulator="gas" name="velocity"/>
            <Variable simulator="cloud" name="fluid.velocity.z"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="cloud" name="cloud.force_on_fluid.z"/>
            <Variable simulator="gas" name="force_on_fluid"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="cloud" name="cloud.force_coefficient"/>
            <Variable simulator="gas" name="force_coefficient"/>
        </VariableConnection>
    </Connections>
</OspSystemStructure>
