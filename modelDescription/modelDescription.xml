<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="ParticleDrag" guid="{9bfaed1a-74bf-0935-5069-d34b9e831eda}" description="A solid sphere in a uniform fluid under Schiller-Naumann drag (LAMMPS fix viscous/nonlinear), with optional gravity and buoyancy" version="0.1.0" generationTool="particle-drag-fmu 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="ParticleDrag" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="true" maxOutputDerivativeOrder="1" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
    </Unit>
    <Unit name="kg/m3">
      <BaseUnit kg="1" m="-3"/>
    </Unit>
    <Unit name="Pa.s">
      <BaseUnit kg="1" m="-1" s="-1"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="1">
      <BaseUnit/>
    </Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <SimpleType name="SolverMethod">
      <Enumeration>
        <Item name="exponential_rosenbrock" value="1" description="Exponential Rosenbrock, error-controlled (solver.tolerance), unconditionally stable (default): exprb54s4 (order 5, stiff order 4) below tolerance 1e-7, exprb43 (order 4) from 1e-7 up"/>
        <Item name="exponential_euler" value="2" description="Exponential Euler with frozen drag coefficient (OpenFOAM analytical): 1st order, fixed step (solver.step), unconditionally stable"/>
        <Item name="velocity_verlet" value="3" description="Velocity Verlet with drag at the half-step velocity (LAMMPS nve/sphere + viscous/nonlinear): fixed step, stable for h &lt; 2/(beta*(1+alpha))"/>
        <Item name="explicit_euler" value="4" description="Explicit Euler: 1st order, fixed step, stable for h &lt; 2/(beta*(1+alpha))"/>
        <Item name="rk4" value="5" description="Classic Runge-Kutta: 4th order, fixed step, stable for h &lt; 2.785/(beta*(1+alpha))"/>
        <Item name="dopri5" value="6" description="Dormand-Prince 5(4): error-controlled (solver.tolerance), explicit"/>
        <Item name="exponential_rosenbrock_43" value="7" description="Exponential Rosenbrock exprb43: order 4, error-controlled (solver.tolerance), unconditionally stable"/>
      </Enumeration>
    </SimpleType>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logStatusWarning" description="Messages of calls that return fmi2Warning"/>
    <Category name="logStatusDiscard" description="Messages of calls that return fmi2Discard"/>
    <Category name="logStatusError" description="Messages of calls that return fmi2Error"/>
    <Category name="logStatusFatal" description="Messages of calls that return fmi2Fatal"/>
    <Category name="logCalls" description="Every fmi2 call with its arguments (variables by name, values, times), and the values a getter returned (debug)"/>
    <Category name="logSolver" description="Integrator statistics of every communication step (debug)"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="1.0" stepSize="0.01"/>
  <ModelVariables>
    <ScalarVariable name="fluid.velocity.x" valueReference="0" description="Fluid velocity, x component (uniform around the particle; at rest by default)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="fluid.velocity.y" valueReference="1" description="Fluid velocity, y component (uniform around the particle; at rest by default)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="fluid.velocity.z" valueReference="2" description="Fluid velocity, z component (uniform around the particle; at rest by default)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="fluid.density" valueReference="3" description="Fluid density rho_f (&gt; 0)" causality="input" variability="continuous">
      <Real unit="kg/m3" min="0.0" start="1.2"/>
    </ScalarVariable>
    <ScalarVariable name="fluid.viscosity" valueReference="4" description="Fluid dynamic viscosity mu_f (&gt; 0)" causality="input" variability="continuous">
      <Real unit="Pa.s" min="0.0" start="1.8e-5"/>
    </ScalarVariable>
    <ScalarVariable name="particle.radius" valueReference="5" description="Particle radius r (&gt; 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" start="5e-5"/>
    </ScalarVariable>
    <ScalarVariable name="particle.density" valueReference="6" description="Particle material density rho_p (&gt; 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg/m3" min="0.0" start="2650.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle.initial_position.x" valueReference="7" description="Particle position at the start time, x component" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle.initial_position.y" valueReference="8" description="Particle position at the start time, y component" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle.initial_position.z" valueReference="9" description="Particle position at the start time, z component" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle.initial_velocity.x" valueReference="10" description="Particle velocity at the start time, x component" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle.initial_velocity.y" valueReference="11" description="Particle velocity at the start time, y component" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle.initial_velocity.z" valueReference="12" description="Particle velocity at the start time, z component" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="gravity.enabled" valueReference="13" description="Apply gravity m*g (off by default: drag only, as the LAMMPS fix)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="gravity.x" valueReference="14" description="Gravitational acceleration, x component (used when gravity.enabled)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="gravity.y" valueReference="15" description="Gravitational acceleration, y component (used when gravity.enabled)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="gravity.z" valueReference="16" description="Gravitational acceleration, z component (used when gravity.enabled)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" start="-9.80665"/>
    </ScalarVariable>
    <ScalarVariable name="buoyancy.enabled" valueReference="17" description="Apply Archimedes buoyancy -rho_f*V*g (acts only together with gravity)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="solver.method" valueReference="18" description="Integration method (enumeration SolverMethod; default exponential_rosenbrock)" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="SolverMethod" min="1" max="7" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="solver.tolerance" valueReference="19" description="Relative tolerance of the error-controlled methods (a master&apos;s tighter fmi2SetupExperiment tolerance wins)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="1e-14" max="0.1" start="1e-9"/>
    </ScalarVariable>
    <ScalarVariable name="solver.step" valueReference="20" description="Internal step of the fixed-step methods; 0 = one step per communication step, sub-stepped to stay stable (ignored by the error-controlled methods)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle.position.x" valueReference="21" description="Particle position, x component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="particle.position.y" valueReference="22" description="Particle position, y component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="particle.position.z" valueReference="23" description="Particle position, z component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="particle.velocity.x" valueReference="24" description="Particle velocity, x component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="particle.velocity.y" valueReference="25" description="Particle velocity, y component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="particle.velocity.z" valueReference="26" description="Particle velocity, z component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="particle.drag_force.x" valueReference="27" description="Drag force of the fluid on the particle at the current time, x component" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="particle.drag_force.y" valueReference="28" description="Drag force of the fluid on the particle at the current time, y component" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="particle.drag_force.z" valueReference="29" description="Drag force of the fluid on the particle at the current time, z component" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="particle.reynolds" valueReference="30" description="Particle Reynolds number rho_f*|v - u_f|*2r/mu_f at the current time" causality="output" variability="continuous" initial="calculated">
      <Real unit="1" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="solver.steps" valueReference="31" description="Internal integrator steps accepted in the last fmi2DoStep" causality="output" variability="discrete" initial="calculated">
      <Integer min="0"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="22" dependencies=""/>
      <Unknown index="23" dependencies=""/>
      <Unknown index="24" dependencies=""/>
      <Unknown index="25" dependencies=""/>
      <Unknown index="26" dependencies=""/>
      <Unknown index="27" dependencies=""/>
      <Unknown index="28" dependencies="1 2 3 4 5"/>
      <Unknown index="29" dependencies="1 2 3 4 5"/>
      <Unknown index="30" dependencies="1 2 3 4 5"/>
      <Unknown index="31" dependencies="1 2 3 4 5"/>
      <Unknown index="32" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="22" dependencies="8"/>
      <Unknown index="23" dependencies="9"/>
      <Unknown index="24" dependencies="10"/>
      <Unknown index="25" dependencies="11"/>
      <Unknown index="26" dependencies="12"/>
      <Unknown index="27" dependencies="13"/>
      <Unknown index="28" dependencies="1 2 3 4 5 6 11 12 13"/>
      <Unknown index="29" dependencies="1 2 3 4 5 6 11 12 13"/>
      <Unknown index="30" dependencies="1 2 3 4 5 6 11 12 13"/>
      <Unknown index="31" dependencies="1 2 3 4 5 6 11 12 13"/>
      <Unknown index="32" dependencies=""/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
