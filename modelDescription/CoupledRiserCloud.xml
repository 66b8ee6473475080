<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="CoupledRiserCloud" guid="{82ee5697-997b-4631-6a91-1d4550a8ecb9}" description="100 parcels of 100 um sand in a riser&apos;s gas (two-way coupled with RiserGas): drag, gravity, buoyancy" version="0.1.0" generationTool="particle-drag-fmu 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="CoupledRiserCloud" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="true" maxOutputDerivativeOrder="1" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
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
    <Unit name="kg">
      <BaseUnit kg="1"/>
    </Unit>
    <Unit name="kg/s">
      <BaseUnit kg="1" s="-1"/>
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
    <ScalarVariable name="fluid.velocity.x" valueReference="0" description="Fluid velocity, x component (uniform around the particle)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="fluid.velocity.y" valueReference="1" description="Fluid velocity, y component (uniform around the particle)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="fluid.velocity.z" valueReference="2" description="Fluid velocity, z component (uniform around the particle)" causality="input" variability="continuous">
      <Real unit="m/s" start="11.67"/>
    </ScalarVariable>
    <ScalarVariable name="fluid.density" valueReference="3" description="Fluid density rho_f (&gt; 0)" causality="input" variability="continuous">
      <Real unit="kg/m3" min="0.0" start="1.2"/>
    </ScalarVariable>
    <ScalarVariable name="fluid.viscosity" valueReference="4" description="Fluid dynamic viscosity mu_f (&gt; 0)" causality="input" variability="continuous">
      <Real unit="Pa.s" min="0.0" start="1.8e-5"/>
    </ScalarVariable>
    <ScalarVariable name="cloud.parcel_size" valueReference="5" description="Real particles per parcel (&gt; 0): every parcel stands for this many identical particles" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" start="6792452.83"/>
    </ScalarVariable>
    <ScalarVariable name="cloud.radius" valueReference="6" description="Radius of every parcel (&gt; 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" start="5e-5"/>
    </ScalarVariable>
    <ScalarVariable name="cloud.density" valueReference="7" description="Material density of every parcel (&gt; 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg/m3" min="0.0" start="2650.0"/>
    </ScalarVariable>
    <ScalarVariable name="cloud.initial_velocity.x" valueReference="8" description="Velocity of every parcel at the start time, x component" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="cloud.initial_velocity.y" valueReference="9" description="Velocity of every parcel at the start time, y component" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="cloud.initial_velocity.z" valueReference="10" description="Velocity of every parcel at the start time, z component" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="11.09"/>
    </ScalarVariable>
    <ScalarVariable name="gravity.x" valueReference="11" description="Gravitational acceleration, x component" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="gravity.y" valueReference="12" description="Gravitational acceleration, y component" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="gravity.z" valueReference="13" description="Gravitational acceleration, z component" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" start="-9.80665"/>
    </ScalarVariable>
    <ScalarVariable name="solver.method" valueReference="14" description="Integration method (enumeration SolverMethod; default exponential_rosenbrock)" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="SolverMethod" min="1" max="7" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="solver.tolerance" valueReference="15" description="Relative tolerance of the error-controlled methods (a master&apos;s tighter fmi2SetupExperiment tolerance wins)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="1e-14" max="0.1" start="1e-9"/>
    </ScalarVariable>
    <ScalarVariable name="solver.step" valueReference="16" description="Internal step of the fixed-step methods; 0 = one step per communication step, sub-stepped to stay stable (ignored by the error-controlled methods)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="cloud.threads" valueReference="17" description="Threads of this instance for the cloud&apos;s step and sums, from 1024 parcels on (0 = RAYON_NUM_THREADS if set, else one per core; 1 = the calling thread only); no output depends on it" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="1024" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="cloud.count" valueReference="18" description="Parcels in the cloud (those not escaped)" causality="output" variability="discrete" initial="calculated">
      <Integer min="0"/>
    </ScalarVariable>
    <ScalarVariable name="cloud.mass" valueReference="19" description="Mass of the real particles in the cloud: parcel_size times the parcels&apos; mass" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="cloud.mean_position.x" valueReference="20" description="Mass-weighted mean position of the cloud, x component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="cloud.mean_position.y" valueReference="21" description="Mass-weighted mean position of the cloud, y component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="cloud.mean_position.z" valueReference="22" description="Mass-weighted mean position of the cloud, z component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="cloud.mean_velocity.x" valueReference="23" description="Mass-weighted mean velocity of the cloud, x component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="cloud.mean_velocity.y" valueReference="24" description="Mass-weighted mean velocity of the cloud, y component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="cloud.mean_velocity.z" valueReference="25" description="Mass-weighted mean velocity of the cloud, z component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="cloud.max_reynolds" valueReference="26" description="Largest particle Reynolds number in the cloud" causality="output" variability="continuous" initial="calculated">
      <Real unit="1" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="cloud.force_on_fluid.x" valueReference="27" description="Force of the cloud on the fluid, x component: minus the sum over parcels of parcel_size times the drag, pressure-gradient and added-mass forces (not gravity or buoyancy)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="cloud.force_on_fluid.y" valueReference="28" description="Force of the cloud on the fluid, y component: minus the sum over parcels of parcel_size times the drag, pressure-gradient and added-mass forces (not gravity or buoyancy)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="cloud.force_on_fluid.z" valueReference="29" description="Force of the cloud on the fluid, z component: minus the sum over parcels of parcel_size times the drag, pressure-gradient and added-mass forces (not gravity or buoyancy)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="cloud.force_coefficient" valueReference="30" description="Sum over parcels of parcel_size*k*(1 + alpha): a change du of the fluid velocity along the slip changes cloud.force_on_fluid by -force_coefficient*du (for a semi-implicit coupling)" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg/s" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="solver.steps" valueReference="31" description="Internal integrator steps accepted in the last fmi2DoStep, summed over the parcels" causality="output" variability="discrete" initial="calculated">
      <Integer min="0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[1].radius" valueReference="32" description="Radius of parcel 1" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[2].radius" valueReference="33" description="Radius of parcel 2" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[3].radius" valueReference="34" description="Radius of parcel 3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[4].radius" valueReference="35" description="Radius of parcel 4" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[5].radius" valueReference="36" description="Radius of parcel 5" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[6].radius" valueReference="37" description="Radius of parcel 6" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[7].radius" valueReference="38" description="Radius of parcel 7" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[8].radius" valueReference="39" description="Radius of parcel 8" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[9].radius" valueReference="40" description="Radius of parcel 9" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[10].radius" valueReference="41" description="Radius of parcel 10" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[11].radius" valueReference="42" description="Radius of parcel 11" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[12].radius" valueReference="43" description="Radius of parcel 12" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[13].radius" valueReference="44" description="Radius of parcel 13" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[14].radius" valueReference="45" description="Radius of parcel 14" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[15].radius" valueReference="46" description="Radius of parcel 15" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[16].radius" valueReference="47" description="Radius of parcel 16" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[17].radius" valueReference="48" description="Radius of parcel 17" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[18].radius" valueReference="49" description="Radius of parcel 18" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[19].radius" valueReference="50" description="Radius of parcel 19" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[20].radius" valueReference="51" description="Radius of parcel 20" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[21].radius" valueReference="52" description="Radius of parcel 21" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[22].radius" valueReference="53" description="Radius of parcel 22" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[23].radius" valueReference="54" description="Radius of parcel 23" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[24].radius" valueReference="55" description="Radius of parcel 24" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[25].radius" valueReference="56" description="Radius of parcel 25" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[26].radius" valueReference="57" description="Radius of parcel 26" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[27].radius" valueReference="58" description="Radius of parcel 27" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[28].radius" valueReference="59" description="Radius of parcel 28" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[29].radius" valueReference="60" description="Radius of parcel 29" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[30].radius" valueReference="61" description="Radius of parcel 30" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[31].radius" valueReference="62" description="Radius of parcel 31" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[32].radius" valueReference="63" description="Radius of parcel 32" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[33].radius" valueReference="64" description="Radius of parcel 33" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[34].radius" valueReference="65" description="Radius of parcel 34" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[35].radius" valueReference="66" description="Radius of parcel 35" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[36].radius" valueReference="67" description="Radius of parcel 36" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[37].radius" valueReference="68" description="Radius of parcel 37" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[38].radius" valueReference="69" description="Radius of parcel 38" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[39].radius" valueReference="70" description="Radius of parcel 39" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[40].radius" valueReference="71" description="Radius of parcel 40" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[41].radius" valueReference="72" description="Radius of parcel 41" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[42].radius" valueReference="73" description="Radius of parcel 42" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[43].radius" valueReference="74" description="Radius of parcel 43" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[44].radius" valueReference="75" description="Radius of parcel 44" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[45].radius" valueReference="76" description="Radius of parcel 45" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[46].radius" valueReference="77" description="Radius of parcel 46" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[47].radius" valueReference="78" description="Radius of parcel 47" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[48].radius" valueReference="79" description="Radius of parcel 48" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[49].radius" valueReference="80" description="Radius of parcel 49" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[50].radius" valueReference="81" description="Radius of parcel 50" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[51].radius" valueReference="82" description="Radius of parcel 51" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[52].radius" valueReference="83" description="Radius of parcel 52" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[53].radius" valueReference="84" description="Radius of parcel 53" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[54].radius" valueReference="85" description="Radius of parcel 54" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[55].radius" valueReference="86" description="Radius of parcel 55" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[56].radius" valueReference="87" description="Radius of parcel 56" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[57].radius" valueReference="88" description="Radius of parcel 57" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[58].radius" valueReference="89" description="Radius of parcel 58" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[59].radius" valueReference="90" description="Radius of parcel 59" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[60].radius" valueReference="91" description="Radius of parcel 60" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[61].radius" valueReference="92" description="Radius of parcel 61" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[62].radius" valueReference="93" description="Radius of parcel 62" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[63].radius" valueReference="94" description="Radius of parcel 63" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[64].radius" valueReference="95" description="Radius of parcel 64" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[65].radius" valueReference="96" description="Radius of parcel 65" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[66].radius" valueReference="97" description="Radius of parcel 66" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[67].radius" valueReference="98" description="Radius of parcel 67" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[68].radius" valueReference="99" description="Radius of parcel 68" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[69].radius" valueReference="100" description="Radius of parcel 69" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[70].radius" valueReference="101" description="Radius of parcel 70" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[71].radius" valueReference="102" description="Radius of parcel 71" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[72].radius" valueReference="103" description="Radius of parcel 72" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[73].radius" valueReference="104" description="Radius of parcel 73" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[74].radius" valueReference="105" description="Radius of parcel 74" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[75].radius" valueReference="106" description="Radius of parcel 75" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[76].radius" valueReference="107" description="Radius of parcel 76" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[77].radius" valueReference="108" description="Radius of parcel 77" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[78].radius" valueReference="109" description="Radius of parcel 78" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[79].radius" valueReference="110" description="Radius of parcel 79" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[80].radius" valueReference="111" description="Radius of parcel 80" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[81].radius" valueReference="112" description="Radius of parcel 81" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[82].radius" valueReference="113" description="Radius of parcel 82" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[83].radius" valueReference="114" description="Radius of parcel 83" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[84].radius" valueReference="115" description="Radius of parcel 84" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[85].radius" valueReference="116" description="Radius of parcel 85" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[86].radius" valueReference="117" description="Radius of parcel 86" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[87].radius" valueReference="118" description="Radius of parcel 87" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[88].radius" valueReference="119" description="Radius of parcel 88" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[89].radius" valueReference="120" description="Radius of parcel 89" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[90].radius" valueReference="121" description="Radius of parcel 90" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[91].radius" valueReference="122" description="Radius of parcel 91" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[92].radius" valueReference="123" description="Radius of parcel 92" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[93].radius" valueReference="124" description="Radius of parcel 93" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[94].radius" valueReference="125" description="Radius of parcel 94" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[95].radius" valueReference="126" description="Radius of parcel 95" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[96].radius" valueReference="127" description="Radius of parcel 96" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[97].radius" valueReference="128" description="Radius of parcel 97" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[98].radius" valueReference="129" description="Radius of parcel 98" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[99].radius" valueReference="130" description="Radius of parcel 99" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[100].radius" valueReference="131" description="Radius of parcel 100" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[1].density" valueReference="132" description="Material density of parcel 1" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg/m3" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[2].density" valueReference="133" description="Material density of parcel 2" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg/m3" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[3].density" valueReference="134" description="Material density of parcel 3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg/m3" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[4].density" valueReference="135" description="Material density of parcel 4" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg/m3" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[5].density" valueReference="136" description="Material density of parcel 5" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg/m3" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[6].density" valueReference="137" description="Material density of parcel 6" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg/m3" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[7].density" valueReference="138" description="Material density of parcel 7" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg/m3" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[8].density" valueReference="139" description="Material density of parcel 8" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg/m3" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[9].density" valueReference="140" description="Material density of parcel 9" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg/m3" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[10].density" valueReference="141" description="Material density of parcel 10" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg/m3" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[11].density" valueReference="142" description="Material density of parcel 11" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg/m3" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[12].density" valueReference="143" description="Material density of parcel 12" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg/m3" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[13].density" valueReference="144" description="Material density of parcel 13" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg/m3" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[14].density" valueReference="145" description="Material density of parcel 14" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg/m3" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[15].density" valueReference="146" description="Material density of parcel 15" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg/m3" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[16].density" valueReference="147" description="Material density of parcel 16" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg/m3" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[17].density" valueReference="148" description="Material density of parcel 17" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg/m3" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[18].density" valueReference="149" description="Material density of parcel 18" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg/m3" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[19].density" valueReference="150" description="Material density of parcel 19" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg/m3" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[20].density" valueReference="151" description="Material density of parcel 20" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg/m3" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[21].density" valueReference="152" description="Material density of parcel 21" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg/m3" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[22].density" valueReference="153" description="Material density of parcel 22" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg/m3" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[23].density" valueReference="154" description="Material density of parcel 23" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg/m3" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[24].density" valueReference="155" description="Material density of parcel 24" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg/m3" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[25].density" valueReference="156" description="Material density of parcel 25" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg/m3" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[26].density" valueReference="157" description="Material density of parcel 26" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg/m3" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[27].density" valueReference="158" description="Material density of parcel 27" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg/m3" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[28].density" valueReference="159" description="Material density of parcel 28" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg/m3" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[29].density" valueReference="160" description="Material density of parcel 29" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg/m3" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[30].density" valueReference="161" description="Material density of parcel 30" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg/m3" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[31].density" valueReference="162" description="Material density of parcel 31" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg/m3" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[32].density" valueReference="163" description="Material density of parcel 32" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg/m3" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[33].density" valueReference="164" description="Material density of parcel 33" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg/m3" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[34].density" valueReference="165" description="Material density of parcel 34" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg/m3" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[35].density" valueReference="166" description="Material density of parcel 35" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg/m3" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[36].density" valueReference="167" description="Material density of parcel 36" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg/m3" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[37].density" valueReference="168" description="Material density of parcel 37" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg/m3" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[38].density" valueReference="169" description="Material density of parcel 38" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg/m3" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[39].density" valueReference="170" description="Material density of parcel 39" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg/m3" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[40].density" valueReference="171" description="Material density of parcel 40" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg/m3" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[41].density" valueReference="172" description="Material density of parcel 41" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg/m3" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[42].density" valueReference="173" description="Material density of parcel 42" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg/m3" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[43].density" valueReference="174" description="Material density of parcel 43" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg/m3" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[44].density" valueReference="175" description="Material density of parcel 44" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg/m3" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[45].density" valueReference="176" description="Material density of parcel 45" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg/m3" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[46].density" valueReference="177" description="Material density of parcel 46" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg/m3" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[47].density" valueReference="178" description="Material density of parcel 47" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg/m3" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[48].density" valueReference="179" description="Material density of parcel 48" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg/m3" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[49].density" valueReference="180" description="Material density of parcel 49" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg/m3" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[50].density" valueReference="181" description="Material density of parcel 50" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg/m3" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[51].density" valueReference="182" description="Material density of parcel 51" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg/m3" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[52].density" valueReference="183" description="Material density of parcel 52" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg/m3" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[53].density" valueReference="184" description="Material density of parcel 53" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg/m3" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[54].density" valueReference="185" description="Material density of parcel 54" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg/m3" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[55].density" valueReference="186" description="Material density of parcel 55" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg/m3" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[56].density" valueReference="187" description="Material density of parcel 56" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg/m3" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[57].density" valueReference="188" description="Material density of parcel 57" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg/m3" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[58].density" valueReference="189" description="Material density of parcel 58" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg/m3" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[59].density" valueReference="190" description="Material density of parcel 59" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg/m3" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[60].density" valueReference="191" description="Material density of parcel 60" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg/m3" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[61].density" valueReference="192" description="Material density of parcel 61" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg/m3" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[62].density" valueReference="193" description="Material density of parcel 62" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg/m3" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[63].density" valueReference="194" description="Material density of parcel 63" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg/m3" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[64].density" valueReference="195" description="Material density of parcel 64" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg/m3" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[65].density" valueReference="196" description="Material density of parcel 65" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg/m3" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[66].density" valueReference="197" description="Material density of parcel 66" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg/m3" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[67].density" valueReference="198" description="Material density of parcel 67" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg/m3" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[68].density" valueReference="199" description="Material density of parcel 68" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg/m3" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[69].density" valueReference="200" description="Material density of parcel 69" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg/m3" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[70].density" valueReference="201" description="Material density of parcel 70" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg/m3" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[71].density" valueReference="202" description="Material density of parcel 71" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg/m3" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[72].density" valueReference="203" description="Material density of parcel 72" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg/m3" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[73].density" valueReference="204" description="Material density of parcel 73" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg/m3" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[74].density" valueReference="205" description="Material density of parcel 74" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg/m3" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[75].density" valueReference="206" description="Material density of parcel 75" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg/m3" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[76].density" valueReference="207" description="Material density of parcel 76" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg/m3" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[77].density" valueReference="208" description="Material density of parcel 77" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg/m3" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[78].density" valueReference="209" description="Material density of parcel 78" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg/m3" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[79].density" valueReference="210" description="Material density of parcel 79" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg/m3" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[80].density" valueReference="211" description="Material density of parcel 80" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg/m3" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[81].density" valueReference="212" description="Material density of parcel 81" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg/m3" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[82].density" valueReference="213" description="Material density of parcel 82" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg/m3" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[83].density" valueReference="214" description="Material density of parcel 83" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg/m3" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[84].density" valueReference="215" description="Material density of parcel 84" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg/m3" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[85].density" valueReference="216" description="Material density of parcel 85" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg/m3" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[86].density" valueReference="217" description="Material density of parcel 86" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg/m3" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[87].density" valueReference="218" description="Material density of parcel 87" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg/m3" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[88].density" valueReference="219" description="Material density of parcel 88" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg/m3" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[89].density" valueReference="220" description="Material density of parcel 89" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg/m3" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[90].density" valueReference="221" description="Material density of parcel 90" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg/m3" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[91].density" valueReference="222" description="Material density of parcel 91" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg/m3" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[92].density" valueReference="223" description="Material density of parcel 92" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg/m3" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[93].density" valueReference="224" description="Material density of parcel 93" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg/m3" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[94].density" valueReference="225" description="Material density of parcel 94" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg/m3" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[95].density" valueReference="226" description="Material density of parcel 95" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg/m3" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[96].density" valueReference="227" description="Material density of parcel 96" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg/m3" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[97].density" valueReference="228" description="Material density of parcel 97" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg/m3" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[98].density" valueReference="229" description="Material density of parcel 98" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg/m3" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[99].density" valueReference="230" description="Material density of parcel 99" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg/m3" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[100].density" valueReference="231" description="Material density of parcel 100" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg/m3" min="0.0"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="19" dependencies=""/>
      <Unknown index="20" dependencies=""/>
      <Unknown index="21" dependencies=""/>
      <Unknown index="22" dependencies=""/>
      <Unknown index="23" dependencies=""/>
      <Unknown index="24" dependencies=""/>
      <Unknown index="25" dependencies=""/>
      <Unknown index="26" dependencies=""/>
      <Unknown index="27" dependencies="1 2 3 4 5"/>
      <Unknown index="28" dependencies="1 2 3 4 5"/>
      <Unknown index="29" dependencies="1 2 3 4 5"/>
      <Unknown index="30" dependencies="1 2 3 4 5"/>
      <Unknown index="31" dependencies="1 2 3 4 5"/>
      <Unknown index="32" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="19" dependencies="6 7 8 9 10 11"/>
      <Unknown index="20" dependencies="6 7 8 9 10 11"/>
      <Unknown index="21" dependencies="6 7 8 9 10 11"/>
      <Unknown index="22" dependencies="6 7 8 9 10 11"/>
      <Unknown index="23" dependencies="6 7 8 9 10 11"/>
      <Unknown index="24" dependencies="6 7 8 9 10 11"/>
      <Unknown index="25" dependencies="6 7 8 9 10 11"/>
      <Unknown index="26" dependencies="6 7 8 9 10 11"/>
      <Unknown index="27" dependencies="1 2 3 4 5 6 7 8 9 10 11"/>
      <Unknown index="28" dependencies="1 2 3 4 5 6 7 8 9 10 11"/>
      <Unknown index="29" dependencies="1 2 3 4 5 6 7 8 9 10 11"/>
      <Unknown index="30" dependencies="1 2 3 4 5 6 7 8 9 10 11"/>
      <Unknown index="31" dependencies="1 2 3 4 5 6 7 8 9 10 11"/>
      <Unknown index="32" dependencies=""/>
      <Unknown index="33" dependencies="7"/>
      <Unknown index="34" dependencies="7"/>
      <Unknown index="35" dependencies="7"/>
      <Unknown index="36" dependencies="7"/>
      <Unknown index="37" dependencies="7"/>
      <Unknown index="38" dependencies="7"/>
      <Unknown index="39" dependencies="7"/>
      <Unknown index="40" dependencies="7"/>
      <Unknown index="41" dependencies="7"/>
      <Unknown index="42" dependencies="7"/>
      <Unknown index="43" dependencies="7"/>
      <Unknown index="44" dependencies="7"/>
      <Unknown index="45" dependencies="7"/>
      <Unknown index="46" dependencies="7"/>
      <Unknown index="47" dependencies="7"/>
      <Unknown index="48" dependencies="7"/>
      <Unknown index="49" dependencies="7"/>
      <Unknown index="50" dependencies="7"/>
      <Unknown index="51" dependencies="7"/>
      <Unknown index="52" dependencies="7"/>
      <Unknown index="53" dependencies="7"/>
      <Unknown index="54" dependencies="7"/>
      <Unknown index="55" dependencies="7"/>
      <Unknown index="56" dependencies="7"/>
      <Unknown index="57" dependencies="7"/>
      <Unknown index="58" dependencies="7"/>
      <Unknown index="59" dependencies="7"/>
      <Unknown index="60" dependencies="7"/>
      <Unknown index="61" dependencies="7"/>
      <Unknown index="62" dependencies="7"/>
      <Unknown index="63" dependencies="7"/>
      <Unknown index="64" dependencies="7"/>
      <Unknown index="65" dependencies="7"/>
      <Unknown index="66" dependencies="7"/>
      <Unknown index="67" dependencies="7"/>
      <Unknown index="68" dependencies="7"/>
      <Unknown index="69" dependencies="7"/>
      <Unknown index="70" dependencies="7"/>
      <Unknown index="71" dependencies="7"/>
      <Unknown index="72" dependencies="7"/>
      <Unknown index="73" dependencies="7"/>
      <Unknown index="74" dependencies="7"/>
      <Unknown index="75" dependencies="7"/>
      <Unknown index="76" dependencies="7"/>
      <Unknown index="77" dependencies="7"/>
      <Unknown index="78" dependencies="7"/>
      <Unknown index="79" dependencies="7"/>
      <Unknown index="80" dependencies="7"/>
      <Unknown index="81" dependencies="7"/>
      <Unknown index="82" dependencies="7"/>
      <Unknown index="83" dependencies="7"/>
      <Unknown index="84" dependencies="7"/>
      <Unknown index="85" dependencies="7"/>
      <Unknown index="86" dependencies="7"/>
      <Unknown index="87" dependencies="7"/>
      <Unknown index="88" dependencies="7"/>
      <Unknown index="89" dependencies="7"/>
      <Unknown index="90" dependencies="7"/>
      <Unknown index="91" dependencies="7"/>
      <Unknown index="92" dependencies="7"/>
      <Unknown index="93" dependencies="7"/>
      <Unknown index="94" dependencies="7"/>
      <Unknown index="95" dependencies="7"/>
      <Unknown index="96" dependencies="7"/>
      <Unknown index="97" dependencies="7"/>
      <Unknown index="98" dependencies="7"/>
      <Unknown index="99" dependencies="7"/>
      <Unknown index="100" dependencies="7"/>
      <Unknown index="101" dependencies="7"/>
      <Unknown index="102" dependencies="7"/>
      <Unknown index="103" dependencies="7"/>
      <Unknown index="104" dependencies="7"/>
      <Unknown index="105" dependencies="7"/>
      <Unknown index="106" dependencies="7"/>
      <Unknown index="107" dependencies="7"/>
      <Unknown index="108" dependencies="7"/>
      <Unknown index="109" dependencies="7"/>
      <Unknown index="110" dependencies="7"/>
      <Unknown index="111" dependencies="7"/>
      <Unknown index="112" dependencies="7"/>
      <Unknown index="113" dependencies="7"/>
      <Unknown index="114" dependencies="7"/>
      <Unknown index="115" dependencies="7"/>
      <Unknown index="116" dependencies="7"/>
      <Unknown index="117" dependencies="7"/>
      <Unknown index="118" dependencies="7"/>
      <Unknown index="119" dependencies="7"/>
      <Unknown index="120" dependencies="7"/>
      <Unknown index="121" dependencies="7"/>
      <Unknown index="122" dependencies="7"/>
      <Unknown index="123" dependencies="7"/>
      <Unknown index="124" dependencies="7"/>
      <Unknown index="125" dependencies="7"/>
      <Unknown index="126" dependencies="7"/>
      <Unknown index="127" dependencies="7"/>
      <Unknown index="128" dependencies="7"/>
      <Unknown index="129" dependencies="7"/>
      <Unknown index="130" dependencies="7"/>
      <Unknown index="131" dependencies="7"/>
      <Unknown index="132" dependencies="7"/>
      <Unknown index="133" dependencies="8"/>
      <Unknown index="134" dependencies="8"/>
      <Unknown index="135" dependencies="8"/>
      <Unknown index="136" dependencies="8"/>
      <Unknown index="137" dependencies="8"/>
      <Unknown index="138" dependencies="8"/>
      <Unknown index="139" dependencies="8"/>
      <Unknown index="140" dependencies="8"/>
      <Unknown index="141" dependencies="8"/>
      <Unknown index="142" dependencies="8"/>
      <Unknown index="143" dependencies="8"/>
      <Unknown index="144" dependencies="8"/>
      <Unknown index="145" dependencies="8"/>
      <Unknown index="146" dependencies="8"/>
      <Unknown index="147" dependencies="8"/>
      <Unknown index="148" dependencies="8"/>
      <Unknown index="149" dependencies="8"/>
      <Unknown index="150" dependencies="8"/>
      <Unknown index="151" dependencies="8"/>
      <Unknown index="152" dependencies="8"/>
      <Unknown index="153" dependencies="8"/>
      <Unknown index="154" dependencies="8"/>
      <Unknown index="155" dependencies="8"/>
      <Unknown index="156" dependencies="8"/>
      <Unknown index="157" dependencies="8"/>
      <Unknown index="158" dependencies="8"/>
      <Unknown index="159" dependencies="8"/>
      <Unknown index="160" dependencies="8"/>
      <Unknown index="161" dependencies="8"/>
      <Unknown index="162" dependencies="8"/>
      <Unknown index="163" dependencies="8"/>
      <Unknown index="164" dependencies="8"/>
      <Unknown index="165" dependencies="8"/>
      <Unknown index="166" dependencies="8"/>
      <Unknown index="167" dependencies="8"/>
      <Unknown index="168" dependencies="8"/>
      <Unknown index="169" dependencies="8"/>
      <Unknown index="170" dependencies="8"/>
      <Unknown index="171" dependencies="8"/>
      <Unknown index="172" dependencies="8"/>
      <Unknown index="173" dependencies="8"/>
      <Unknown index="174" dependencies="8"/>
      <Unknown index="175" dependencies="8"/>
      <Unknown index="176" dependencies="8"/>
      <Unknown index="177" dependencies="8"/>
      <Unknown index="178" dependencies="8"/>
      <Unknown index="179" dependencies="8"/>
      <Unknown index="180" dependencies="8"/>
      <Unknown index="181" dependencies="8"/>
      <Unknown index="182" dependencies="8"/>
      <Unknown index="183" dependencies="8"/>
      <Unknown index="184" dependencies="8"/>
      <Unknown index="185" dependencies="8"/>
      <Unknown index="186" dependencies="8"/>
      <Unknown index="187" dependencies="8"/>
      <Unknown index="188" dependencies="8"/>
      <Unknown index="189" dependencies="8"/>
      <Unknown index="190" dependencies="8"/>
      <Unknown index="191" dependencies="8"/>
      <Unknown index="192" dependencies="8"/>
      <Unknown index="193" dependencies="8"/>
      <Unknown index="194" dependencies="8"/>
      <Unknown index="195" dependencies="8"/>
      <Unknown index="196" dependencies="8"/>
      <Unknown index="197" dependencies="8"/>
      <Unknown index="198" dependencies="8"/>
      <Unknown index="199" dependencies="8"/>
      <Unknown index="200" dependencies="8"/>
      <Unknown index="201" dependencies="8"/>
      <Unknown index="202" dependencies="8"/>
      <Unknown index="203" dependencies="8"/>
      <Unknown index="204" dependencies="8"/>
      <Unknown index="205" dependencies="8"/>
      <Unknown index="206" dependencies="8"/>
      <Unknown index="207" dependencies="8"/>
      <Unknown index="208" dependencies="8"/>
      <Unknown index="209" dependencies="8"/>
      <Unknown index="210" dependencies="8"/>
      <Unknown index="211" dependencies="8"/>
      <Unknown index="212" dependencies="8"/>
      <Unknown index="213" dependencies="8"/>
      <Unknown index="214" dependencies="8"/>
      <Unknown index="215" dependencies="8"/>
      <Unknown index="216" dependencies="8"/>
      <Unknown index="217" dependencies="8"/>
      <Unknown index="218" dependencies="8"/>
      <Unknown index="219" dependencies="8"/>
      <Unknown index="220" dependencies="8"/>
      <Unknown index="221" dependencies="8"/>
      <Unknown index="222" dependencies="8"/>
      <Unknown index="223" dependencies="8"/>
      <Unknown index="224" dependencies="8"/>
      <Unknown index="225" dependencies="8"/>
      <Unknown index="226" dependencies="8"/>
      <Unknown index="227" dependencies="8"/>
      <Unknown index="228" dependencies="8"/>
      <Unknown index="229" dependencies="8"/>
      <Unknown index="230" dependencies="8"/>
      <Unknown index="231" dependencies="8"/>
      <Unknown index="232" dependencies="8"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
