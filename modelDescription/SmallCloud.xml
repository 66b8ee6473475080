<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="SmallCloud" guid="{db0c8ec1-8d06-5154-9dbb-fa3c1cdb6bd7}" description="50 glass-bead parcels, radius uniform 20-80 um, falling in still air" version="0.1.0" generationTool="particle-drag-fmu 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="SmallCloud" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="true" maxOutputDerivativeOrder="1" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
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
    <ScalarVariable name="cloud.parcel_size" valueReference="5" description="Real particles per parcel (&gt; 0): every parcel stands for this many identical particles" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="cloud.radius.min" valueReference="6" description="Lower bound of the parcels&apos; uniform radius (&gt; 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" start="2e-5"/>
    </ScalarVariable>
    <ScalarVariable name="cloud.radius.max" valueReference="7" description="Upper bound of the parcels&apos; uniform radius (&gt; 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" start="8e-5"/>
    </ScalarVariable>
    <ScalarVariable name="cloud.density" valueReference="8" description="Material density of every parcel (&gt; 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg/m3" min="0.0" start="2500.0"/>
    </ScalarVariable>
    <ScalarVariable name="cloud.initial_velocity.x" valueReference="9" description="Velocity of every parcel at the start time, x component" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="cloud.initial_velocity.y" valueReference="10" description="Velocity of every parcel at the start time, y component" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="cloud.initial_velocity.z" valueReference="11" description="Velocity of every parcel at the start time, z component" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="gravity.x" valueReference="12" description="Gravitational acceleration, x component" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="gravity.y" valueReference="13" description="Gravitational acceleration, y component" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="gravity.z" valueReference="14" description="Gravitational acceleration, z component" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" start="-9.80665"/>
    </ScalarVariable>
    <ScalarVariable name="solver.method" valueReference="15" description="Integration method (enumeration SolverMethod; default exponential_rosenbrock)" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="SolverMethod" min="1" max="7" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="solver.tolerance" valueReference="16" description="Relative tolerance of the error-controlled methods (a master&apos;s tighter fmi2SetupExperiment tolerance wins)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="1e-14" max="0.1" start="1e-9"/>
    </ScalarVariable>
    <ScalarVariable name="solver.step" valueReference="17" description="Internal step of the fixed-step methods; 0 = one step per communication step, sub-stepped to stay stable (ignored by the error-controlled methods)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="cloud.threads" valueReference="18" description="Threads of this instance for the cloud&apos;s step and sums, from 1024 parcels on (0 = RAYON_NUM_THREADS if set, else one per core; 1 = the calling thread only); no output depends on it" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="1024" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="cloud.count" valueReference="19" description="Parcels in the cloud (those not escaped)" causality="output" variability="discrete" initial="calculated">
      <Integer min="0"/>
    </ScalarVariable>
    <ScalarVariable name="cloud.mass" valueReference="20" description="Mass of the real particles in the cloud: parcel_size times the parcels&apos; mass" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="cloud.mean_position.x" valueReference="21" description="Mass-weighted mean position of the cloud, x component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="cloud.mean_position.y" valueReference="22" description="Mass-weighted mean position of the cloud, y component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="cloud.mean_position.z" valueReference="23" description="Mass-weighted mean position of the cloud, z component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="cloud.mean_velocity.x" valueReference="24" description="Mass-weighted mean velocity of the cloud, x component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="cloud.mean_velocity.y" valueReference="25" description="Mass-weighted mean velocity of the cloud, y component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="cloud.mean_velocity.z" valueReference="26" description="Mass-weighted mean velocity of the cloud, z component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="cloud.max_reynolds" valueReference="27" description="Largest particle Reynolds number in the cloud" causality="output" variability="continuous" initial="calculated">
      <Real unit="1" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="cloud.force_on_fluid.x" valueReference="28" description="Force of the cloud on the fluid, x component: minus the sum over parcels of parcel_size times the drag, pressure-gradient and added-mass forces (not gravity or buoyancy)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="cloud.force_on_fluid.y" valueReference="29" description="Force of the cloud on the fluid, y component: minus the sum over parcels of parcel_size times the drag, pressure-gradient and added-mass forces (not gravity or buoyancy)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="cloud.force_on_fluid.z" valueReference="30" description="Force of the cloud on the fluid, z component: minus the sum over parcels of parcel_size times the drag, pressure-gradient and added-mass forces (not gravity or buoyancy)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="cloud.force_coefficient" valueReference="31" description="Sum over parcels of parcel_size*k*(1 + alpha): a change du of the fluid velocity along the slip changes cloud.force_on_fluid by -force_coefficient*du (for a semi-implicit coupling)" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg/s" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="solver.steps" valueReference="32" description="Internal integrator steps accepted in the last fmi2DoStep, summed over the parcels" causality="output" variability="discrete" initial="calculated">
      <Integer min="0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[1].radius" valueReference="33" description="Radius of parcel 1" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[2].radius" valueReference="34" description="Radius of parcel 2" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[3].radius" valueReference="35" description="Radius of parcel 3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[4].radius" valueReference="36" description="Radius of parcel 4" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[5].radius" valueReference="37" description="Radius of parcel 5" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[6].radius" valueReference="38" description="Radius of parcel 6" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[7].radius" valueReference="39" description="Radius of parcel 7" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[8].radius" valueReference="40" description="Radius of parcel 8" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[9].radius" valueReference="41" description="Radius of parcel 9" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[10].radius" valueReference="42" description="Radius of parcel 10" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[11].radius" valueReference="43" description="Radius of parcel 11" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[12].radius" valueReference="44" description="Radius of parcel 12" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[13].radius" valueReference="45" description="Radius of parcel 13" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[14].radius" valueReference="46" description="Radius of parcel 14" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[15].radius" valueReference="47" description="Radius of parcel 15" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[16].radius" valueReference="48" description="Radius of parcel 16" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[17].radius" valueReference="49" description="Radius of parcel 17" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[18].radius" valueReference="50" description="Radius of parcel 18" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[19].radius" valueReference="51" description="Radius of parcel 19" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[20].radius" valueReference="52" description="Radius of parcel 20" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[21].radius" valueReference="53" description="Radius of parcel 21" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[22].radius" valueReference="54" description="Radius of parcel 22" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[23].radius" valueReference="55" description="Radius of parcel 23" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[24].radius" valueReference="56" description="Radius of parcel 24" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[25].radius" valueReference="57" description="Radius of parcel 25" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[26].radius" valueReference="58" description="Radius of parcel 26" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[27].radius" valueReference="59" description="Radius of parcel 27" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[28].radius" valueReference="60" description="Radius of parcel 28" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[29].radius" valueReference="61" description="Radius of parcel 29" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[30].radius" valueReference="62" description="Radius of parcel 30" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[31].radius" valueReference="63" description="Radius of parcel 31" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[32].radius" valueReference="64" description="Radius of parcel 32" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[33].radius" valueReference="65" description="Radius of parcel 33" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[34].radius" valueReference="66" description="Radius of parcel 34" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[35].radius" valueReference="67" description="Radius of parcel 35" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[36].radius" valueReference="68" description="Radius of parcel 36" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[37].radius" valueReference="69" description="Radius of parcel 37" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[38].radius" valueReference="70" description="Radius of parcel 38" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[39].radius" valueReference="71" description="Radius of parcel 39" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[40].radius" valueReference="72" description="Radius of parcel 40" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[41].radius" valueReference="73" description="Radius of parcel 41" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[42].radius" valueReference="74" description="Radius of parcel 42" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[43].radius" valueReference="75" description="Radius of parcel 43" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[44].radius" valueReference="76" description="Radius of parcel 44" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[45].radius" valueReference="77" description="Radius of parcel 45" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[46].radius" valueReference="78" description="Radius of parcel 46" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[47].radius" valueReference="79" description="Radius of parcel 47" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[48].radius" valueReference="80" description="Radius of parcel 48" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[49].radius" valueReference="81" description="Radius of parcel 49" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[50].radius" valueReference="82" description="Radius of parcel 50" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[1].density" valueReference="83" description="Material density of parcel 1" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg/m3" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[2].density" valueReference="84" description="Material density of parcel 2" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg/m3" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[3].density" valueReference="85" description="Material density of parcel 3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg/m3" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[4].density" valueReference="86" description="Material density of parcel 4" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg/m3" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[5].density" valueReference="87" description="Material density of parcel 5" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg/m3" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[6].density" valueReference="88" description="Material density of parcel 6" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg/m3" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[7].density" valueReference="89" description="Material density of parcel 7" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg/m3" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[8].density" valueReference="90" description="Material density of parcel 8" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg/m3" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[9].density" valueReference="91" description="Material density of parcel 9" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg/m3" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[10].density" valueReference="92" description="Material density of parcel 10" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg/m3" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[11].density" valueReference="93" description="Material density of parcel 11" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg/m3" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[12].density" valueReference="94" description="Material density of parcel 12" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg/m3" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[13].density" valueReference="95" description="Material density of parcel 13" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg/m3" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[14].density" valueReference="96" description="Material density of parcel 14" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg/m3" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[15].density" valueReference="97" description="Material density of parcel 15" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg/m3" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[16].density" valueReference="98" description="Material density of parcel 16" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg/m3" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[17].density" valueReference="99" description="Material density of parcel 17" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg/m3" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[18].density" valueReference="100" description="Material density of parcel 18" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg/m3" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[19].density" valueReference="101" description="Material density of parcel 19" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg/m3" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[20].density" valueReference="102" description="Material density of parcel 20" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg/m3" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[21].density" valueReference="103" description="Material density of parcel 21" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg/m3" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[22].density" valueReference="104" description="Material density of parcel 22" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg/m3" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[23].density" valueReference="105" description="Material density of parcel 23" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg/m3" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[24].density" valueReference="106" description="Material density of parcel 24" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg/m3" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[25].density" valueReference="107" description="Material density of parcel 25" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg/m3" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[26].density" valueReference="108" description="Material density of parcel 26" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg/m3" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[27].density" valueReference="109" description="Material density of parcel 27" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg/m3" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[28].density" valueReference="110" description="Material density of parcel 28" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg/m3" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[29].density" valueReference="111" description="Material density of parcel 29" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg/m3" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[30].density" valueReference="112" description="Material density of parcel 30" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg/m3" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[31].density" valueReference="113" description="Material density of parcel 31" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg/m3" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[32].density" valueReference="114" description="Material density of parcel 32" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg/m3" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[33].density" valueReference="115" description="Material density of parcel 33" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg/m3" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[34].density" valueReference="116" description="Material density of parcel 34" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg/m3" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[35].density" valueReference="117" description="Material density of parcel 35" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg/m3" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[36].density" valueReference="118" description="Material density of parcel 36" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg/m3" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[37].density" valueReference="119" description="Material density of parcel 37" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg/m3" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[38].density" valueReference="120" description="Material density of parcel 38" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg/m3" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[39].density" valueReference="121" description="Material density of parcel 39" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg/m3" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[40].density" valueReference="122" description="Material density of parcel 40" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg/m3" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[41].density" valueReference="123" description="Material density of parcel 41" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg/m3" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[42].density" valueReference="124" description="Material density of parcel 42" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg/m3" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[43].density" valueReference="125" description="Material density of parcel 43" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg/m3" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[44].density" valueReference="126" description="Material density of parcel 44" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg/m3" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[45].density" valueReference="127" description="Material density of parcel 45" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg/m3" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[46].density" valueReference="128" description="Material density of parcel 46" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg/m3" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[47].density" valueReference="129" description="Material density of parcel 47" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg/m3" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[48].density" valueReference="130" description="Material density of parcel 48" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg/m3" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[49].density" valueReference="131" description="Material density of parcel 49" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg/m3" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[50].density" valueReference="132" description="Material density of parcel 50" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg/m3" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[1].position.x" valueReference="133" description="Position of parcel 1, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="particle[1].position.y" valueReference="134" description="Position of parcel 1, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="particle[1].position.z" valueReference="135" description="Position of parcel 1, z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="particle[2].position.x" valueReference="136" description="Position of parcel 2, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="particle[2].position.y" valueReference="137" description="Position of parcel 2, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="particle[2].position.z" valueReference="138" description="Position of parcel 2, z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="particle[3].position.x" valueReference="139" description="Position of parcel 3, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="particle[3].position.y" valueReference="140" description="Position of parcel 3, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="particle[3].position.z" valueReference="141" description="Position of parcel 3, z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="particle[4].position.x" valueReference="142" description="Position of parcel 4, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="particle[4].position.y" valueReference="143" description="Position of parcel 4, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="particle[4].position.z" valueReference="144" description="Position of parcel 4, z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="particle[5].position.x" valueReference="145" description="Position of parcel 5, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="particle[5].position.y" valueReference="146" description="Position of parcel 5, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="particle[5].position.z" valueReference="147" description="Position of parcel 5, z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="particle[6].position.x" valueReference="148" description="Position of parcel 6, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="particle[6].position.y" valueReference="149" description="Position of parcel 6, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="particle[6].position.z" valueReference="150" description="Position of parcel 6, z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="particle[7].position.x" valueReference="151" description="Position of parcel 7, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="particle[7].position.y" valueReference="152" description="Position of parcel 7, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="particle[7].position.z" valueReference="153" description="Position of parcel 7, z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="particle[8].position.x" valueReference="154" description="Position of parcel 8, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="particle[8].position.y" valueReference="155" description="Position of parcel 8, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="particle[8].position.z" valueReference="156" description="Position of parcel 8, z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="particle[9].position.x" valueReference="157" description="Position of parcel 9, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="particle[9].position.y" valueReference="158" description="Position of parcel 9, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="particle[9].position.z" valueReference="159" description="Position of parcel 9, z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="particle[10].position.x" valueReference="160" description="Position of parcel 10, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="particle[10].position.y" valueReference="161" description="Position of parcel 10, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="particle[10].position.z" valueReference="162" description="Position of parcel 10, z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="particle[11].position.x" valueReference="163" description="Position of parcel 11, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="particle[11].position.y" valueReference="164" description="Position of parcel 11, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="particle[11].position.z" valueReference="165" description="Position of parcel 11, z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="particle[12].position.x" valueReference="166" description="Position of parcel 12, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="particle[12].position.y" valueReference="167" description="Position of parcel 12, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="particle[12].position.z" valueReference="168" description="Position of parcel 12, z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="particle[13].position.x" valueReference="169" description="Position of parcel 13, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="particle[13].position.y" valueReference="170" description="Position of parcel 13, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="particle[13].position.z" valueReference="171" description="Position of parcel 13, z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="particle[14].position.x" valueReference="172" description="Position of parcel 14, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="particle[14].position.y" valueReference="173" description="Position of parcel 14, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="particle[14].position.z" valueReference="174" description="Position of parcel 14, z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="particle[15].position.x" valueReference="175" description="Position of parcel 15, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="particle[15].position.y" valueReference="176" description="Position of parcel 15, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="particle[15].position.z" valueReference="177" description="Position of parcel 15, z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="particle[16].position.x" valueReference="178" description="Position of parcel 16, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="particle[16].position.y" valueReference="179" description="Position of parcel 16, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="particle[16].position.z" valueReference="180" description="Position of parcel 16, z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="particle[17].position.x" valueReference="181" description="Position of parcel 17, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="particle[17].position.y" valueReference="182" description="Position of parcel 17, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="particle[17].position.z" valueReference="183" description="Position of parcel 17, z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="particle[18].position.x" valueReference="184" description="Position of parcel 18, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="particle[18].position.y" valueReference="185" description="Position of parcel 18, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="particle[18].position.z" valueReference="186" description="Position of parcel 18, z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="particle[19].position.x" valueReference="187" description="Position of parcel 19, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="particle[19].position.y" valueReference="188" description="Position of parcel 19, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="particle[19].position.z" valueReference="189" description="Position of parcel 19, z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="particle[20].position.x" valueReference="190" description="Position of parcel 20, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="particle[20].position.y" valueReference="191" description="Position of parcel 20, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="particle[20].position.z" valueReference="192" description="Position of parcel 20, z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="particle[21].position.x" valueReference="193" description="Position of parcel 21, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="particle[21].position.y" valueReference="194" description="Position of parcel 21, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="particle[21].position.z" valueReference="195" description="Position of parcel 21, z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="particle[22].position.x" valueReference="196" description="Position of parcel 22, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="particle[22].position.y" valueReference="197" description="Position of parcel 22, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="particle[22].position.z" valueReference="198" description="Position of parcel 22, z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="particle[23].position.x" valueReference="199" description="Position of parcel 23, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="particle[23].position.y" valueReference="200" description="Position of parcel 23, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="particle[23].position.z" valueReference="201" description="Position of parcel 23, z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="particle[24].position.x" valueReference="202" description="Position of parcel 24, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="particle[24].position.y" valueReference="203" description="Position of parcel 24, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="particle[24].position.z" valueReference="204" description="Position of parcel 24, z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="particle[25].position.x" valueReference="205" description="Position of parcel 25, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="particle[25].position.y" valueReference="206" description="Position of parcel 25, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="particle[25].position.z" valueReference="207" description="Position of parcel 25, z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="particle[26].position.x" valueReference="208" description="Position of parcel 26, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="particle[26].position.y" valueReference="209" description="Position of parcel 26, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="particle[26].position.z" valueReference="210" description="Position of parcel 26, z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="particle[27].position.x" valueReference="211" description="Position of parcel 27, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="particle[27].position.y" valueReference="212" description="Position of parcel 27, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="particle[27].position.z" valueReference="213" description="Position of parcel 27, z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="particle[28].position.x" valueReference="214" description="Position of parcel 28, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="particle[28].position.y" valueReference="215" description="Position of parcel 28, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="particle[28].position.z" valueReference="216" description="Position of parcel 28, z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="particle[29].position.x" valueReference="217" description="Position of parcel 29, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="particle[29].position.y" valueReference="218" description="Position of parcel 29, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="particle[29].position.z" valueReference="219" description="Position of parcel 29, z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="particle[30].position.x" valueReference="220" description="Position of parcel 30, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="particle[30].position.y" valueReference="221" description="Position of parcel 30, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="particle[30].position.z" valueReference="222" description="Position of parcel 30, z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="particle[31].position.x" valueReference="223" description="Position of parcel 31, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="particle[31].position.y" valueReference="224" description="Position of parcel 31, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="particle[31].position.z" valueReference="225" description="Position of parcel 31, z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="particle[32].position.x" valueReference="226" description="Position of parcel 32, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="particle[32].position.y" valueReference="227" description="Position of parcel 32, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="particle[32].position.z" valueReference="228" description="Position of parcel 32, z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="particle[33].position.x" valueReference="229" description="Position of parcel 33, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="particle[33].position.y" valueReference="230" description="Position of parcel 33, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="particle[33].position.z" valueReference="231" description="Position of parcel 33, z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="particle[34].position.x" valueReference="232" description="Position of parcel 34, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="particle[34].position.y" valueReference="233" description="Position of parcel 34, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="particle[34].position.z" valueReference="234" description="Position of parcel 34, z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="particle[35].position.x" valueReference="235" description="Position of parcel 35, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="particle[35].position.y" valueReference="236" description="Position of parcel 35, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="particle[35].position.z" valueReference="237" description="Position of parcel 35, z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="particle[36].position.x" valueReference="238" description="Position of parcel 36, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="particle[36].position.y" valueReference="239" description="Position of parcel 36, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="particle[36].position.z" valueReference="240" description="Position of parcel 36, z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="particle[37].position.x" valueReference="241" description="Position of parcel 37, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="particle[37].position.y" valueReference="242" description="Position of parcel 37, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="particle[37].position.z" valueReference="243" description="Position of parcel 37, z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="particle[38].position.x" valueReference="244" description="Position of parcel 38, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="particle[38].position.y" valueReference="245" description="Position of parcel 38, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="particle[38].position.z" valueReference="246" description="Position of parcel 38, z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="particle[39].position.x" valueReference="247" description="Position of parcel 39, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="particle[39].position.y" valueReference="248" description="Position of parcel 39, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="particle[39].position.z" valueReference="249" description="Position of parcel 39, z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="particle[40].position.x" valueReference="250" description="Position of parcel 40, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="particle[40].position.y" valueReference="251" description="Position of parcel 40, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="particle[40].position.z" valueReference="252" description="Position of parcel 40, z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="particle[41].position.x" valueReference="253" description="Position of parcel 41, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="particle[41].position.y" valueReference="254" description="Position of parcel 41, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="particle[41].position.z" valueReference="255" description="Position of parcel 41, z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="particle[42].position.x" valueReference="256" description="Position of parcel 42, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="particle[42].position.y" valueReference="257" description="Position of parcel 42, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="particle[42].position.z" valueReference="258" description="Position of parcel 42, z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="particle[43].position.x" valueReference="259" description="Position of parcel 43, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="particle[43].position.y" valueReference="260" description="Position of parcel 43, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="particle[43].position.z" valueReference="261" description="Position of parcel 43, z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="particle[44].position.x" valueReference="262" description="Position of parcel 44, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="particle[44].position.y" valueReference="263" description="Position of parcel 44, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="particle[44].position.z" valueReference="264" description="Position of parcel 44, z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="particle[45].position.x" valueReference="265" description="Position of parcel 45, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="particle[45].position.y" valueReference="266" description="Position of parcel 45, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="particle[45].position.z" valueReference="267" description="Position of parcel 45, z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="particle[46].position.x" valueReference="268" description="Position of parcel 46, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="particle[46].position.y" valueReference="269" description="Position of parcel 46, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="particle[46].position.z" valueReference="270" description="Position of parcel 46, z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="particle[47].position.x" valueReference="271" description="Position of parcel 47, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="particle[47].position.y" valueReference="272" description="Position of parcel 47, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="particle[47].position.z" valueReference="273" description="Position of parcel 47, z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="particle[48].position.x" valueReference="274" description="Position of parcel 48, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="particle[48].position.y" valueReference="275" description="Position of parcel 48, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="particle[48].position.z" valueReference="276" description="Position of parcel 48, z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="particle[49].position.x" valueReference="277" description="Position of parcel 49, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="particle[49].position.y" valueReference="278" description="Position of parcel 49, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="particle[49].position.z" valueReference="279" description="Position of parcel 49, z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="particle[50].position.x" valueReference="280" description="Position of parcel 50, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="particle[50].position.y" valueReference="281" description="Position of parcel 50, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="particle[50].position.z" valueReference="282" description="Position of parcel 50, z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="particle[1].velocity.x" valueReference="283" description="Velocity of parcel 1, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="particle[1].velocity.y" valueReference="284" description="Velocity of parcel 1, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="particle[1].velocity.z" valueReference="285" description="Velocity of parcel 1, z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="particle[2].velocity.x" valueReference="286" description="Velocity of parcel 2, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="particle[2].velocity.y" valueReference="287" description="Velocity of parcel 2, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="particle[2].velocity.z" valueReference="288" description="Velocity of parcel 2, z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="particle[3].velocity.x" valueReference="289" description="Velocity of parcel 3, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="particle[3].velocity.y" valueReference="290" description="Velocity of parcel 3, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="particle[3].velocity.z" valueReference="291" description="Velocity of parcel 3, z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="particle[4].velocity.x" valueReference="292" description="Velocity of parcel 4, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="particle[4].velocity.y" valueReference="293" description="Velocity of parcel 4, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="particle[4].velocity.z" valueReference="294" description="Velocity of parcel 4, z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="particle[5].velocity.x" valueReference="295" description="Velocity of parcel 5, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="particle[5].velocity.y" valueReference="296" description="Velocity of parcel 5, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="particle[5].velocity.z" valueReference="297" description="Velocity of parcel 5, z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="particle[6].velocity.x" valueReference="298" description="Velocity of parcel 6, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="particle[6].velocity.y" valueReference="299" description="Velocity of parcel 6, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="particle[6].velocity.z" valueReference="300" description="Velocity of parcel 6, z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="particle[7].velocity.x" valueReference="301" description="Velocity of parcel 7, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="particle[7].velocity.y" valueReference="302" description="Velocity of parcel 7, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="particle[7].velocity.z" valueReference="303" description="Velocity of parcel 7, z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="particle[8].velocity.x" valueReference="304" description="Velocity of parcel 8, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="particle[8].velocity.y" valueReference="305" description="Velocity of parcel 8, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="particle[8].velocity.z" valueReference="306" description="Velocity of parcel 8, z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="particle[9].velocity.x" valueReference="307" description="Velocity of parcel 9, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="particle[9].velocity.y" valueReference="308" description="Velocity of parcel 9, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="particle[9].velocity.z" valueReference="309" description="Velocity of parcel 9, z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="particle[10].velocity.x" valueReference="310" description="Velocity of parcel 10, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="particle[10].velocity.y" valueReference="311" description="Velocity of parcel 10, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="particle[10].velocity.z" valueReference="312" description="Velocity of parcel 10, z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="particle[11].velocity.x" valueReference="313" description="Velocity of parcel 11, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="particle[11].velocity.y" valueReference="314" description="Velocity of parcel 11, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="particle[11].velocity.z" valueReference="315" description="Velocity of parcel 11, z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="particle[12].velocity.x" valueReference="316" description="Velocity of parcel 12, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="particle[12].velocity.y" valueReference="317" description="Velocity of parcel 12, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="particle[12].velocity.z" valueReference="318" description="Velocity of parcel 12, z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="particle[13].velocity.x" valueReference="319" description="Velocity of parcel 13, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="particle[13].velocity.y" valueReference="320" description="Velocity of parcel 13, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="particle[13].velocity.z" valueReference="321" description="Velocity of parcel 13, z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="particle[14].velocity.x" valueReference="322" description="Velocity of parcel 14, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="particle[14].velocity.y" valueReference="323" description="Velocity of parcel 14, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="particle[14].velocity.z" valueReference="324" description="Velocity of parcel 14, z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="particle[15].velocity.x" valueReference="325" description="Velocity of parcel 15, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="particle[15].velocity.y" valueReference="326" description="Velocity of parcel 15, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="particle[15].velocity.z" valueReference="327" description="Velocity of parcel 15, z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="particle[16].velocity.x" valueReference="328" description="Velocity of parcel 16, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="particle[16].velocity.y" valueReference="329" description="Velocity of parcel 16, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="particle[16].velocity.z" valueReference="330" description="Velocity of parcel 16, z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="particle[17].velocity.x" valueReference="331" description="Velocity of parcel 17, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="particle[17].velocity.y" valueReference="332" description="Velocity of parcel 17, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="particle[17].velocity.z" valueReference="333" description="Velocity of parcel 17, z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="particle[18].velocity.x" valueReference="334" description="Velocity of parcel 18, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="particle[18].velocity.y" valueReference="335" description="Velocity of parcel 18, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="particle[18].velocity.z" valueReference="336" description="Velocity of parcel 18, z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="particle[19].velocity.x" valueReference="337" description="Velocity of parcel 19, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="particle[19].velocity.y" valueReference="338" description="Velocity of parcel 19, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="particle[19].velocity.z" valueReference="339" description="Velocity of parcel 19, z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="particle[20].velocity.x" valueReference="340" description="Velocity of parcel 20, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="particle[20].velocity.y" valueReference="341" description="Velocity of parcel 20, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="particle[20].velocity.z" valueReference="342" description="Velocity of parcel 20, z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="particle[21].velocity.x" valueReference="343" description="Velocity of parcel 21, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="particle[21].velocity.y" valueReference="344" description="Velocity of parcel 21, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="particle[21].velocity.z" valueReference="345" description="Velocity of parcel 21, z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="particle[22].velocity.x" valueReference="346" description="Velocity of parcel 22, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="particle[22].velocity.y" valueReference="347" description="Velocity of parcel 22, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="particle[22].velocity.z" valueReference="348" description="Velocity of parcel 22, z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="particle[23].velocity.x" valueReference="349" description="Velocity of parcel 23, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="particle[23].velocity.y" valueReference="350" description="Velocity of parcel 23, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="particle[23].velocity.z" valueReference="351" description="Velocity of parcel 23, z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="particle[24].velocity.x" valueReference="352" description="Velocity of parcel 24, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="particle[24].velocity.y" valueReference="353" description="Velocity of parcel 24, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="particle[24].velocity.z" valueReference="354" description="Velocity of parcel 24, z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="particle[25].velocity.x" valueReference="355" description="Velocity of parcel 25, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="particle[25].velocity.y" valueReference="356" description="Velocity of parcel 25, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="particle[25].velocity.z" valueReference="357" description="Velocity of parcel 25, z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="particle[26].velocity.x" valueReference="358" description="Velocity of parcel 26, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="particle[26].velocity.y" valueReference="359" description="Velocity of parcel 26, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="particle[26].velocity.z" valueReference="360" description="Velocity of parcel 26, z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="particle[27].velocity.x" valueReference="361" description="Velocity of parcel 27, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="particle[27].velocity.y" valueReference="362" description="Velocity of parcel 27, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="particle[27].velocity.z" valueReference="363" description="Velocity of parcel 27, z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="particle[28].velocity.x" valueReference="364" description="Velocity of parcel 28, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="particle[28].velocity.y" valueReference="365" description="Velocity of parcel 28, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="particle[28].velocity.z" valueReference="366" description="Velocity of parcel 28, z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="particle[29].velocity.x" valueReference="367" description="Velocity of parcel 29, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="particle[29].velocity.y" valueReference="368" description="Velocity of parcel 29, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="particle[29].velocity.z" valueReference="369" description="Velocity of parcel 29, z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="particle[30].velocity.x" valueReference="370" description="Velocity of parcel 30, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="particle[30].velocity.y" valueReference="371" description="Velocity of parcel 30, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="particle[30].velocity.z" valueReference="372" description="Velocity of parcel 30, z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="particle[31].velocity.x" valueReference="373" description="Velocity of parcel 31, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="particle[31].velocity.y" valueReference="374" description="Velocity of parcel 31, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="particle[31].velocity.z" valueReference="375" description="Velocity of parcel 31, z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="particle[32].velocity.x" valueReference="376" description="Velocity of parcel 32, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="particle[32].velocity.y" valueReference="377" description="Velocity of parcel 32, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="particle[32].velocity.z" valueReference="378" description="Velocity of parcel 32, z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="particle[33].velocity.x" valueReference="379" description="Velocity of parcel 33, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="particle[33].velocity.y" valueReference="380" description="Velocity of parcel 33, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="particle[33].velocity.z" valueReference="381" description="Velocity of parcel 33, z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="particle[34].velocity.x" valueReference="382" description="Velocity of parcel 34, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="particle[34].velocity.y" valueReference="383" description="Velocity of parcel 34, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="particle[34].velocity.z" valueReference="384" description="Velocity of parcel 34, z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="particle[35].velocity.x" valueReference="385" description="Velocity of parcel 35, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="particle[35].velocity.y" valueReference="386" description="Velocity of parcel 35, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="particle[35].velocity.z" valueReference="387" description="Velocity of parcel 35, z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="particle[36].velocity.x" valueReference="388" description="Velocity of parcel 36, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="particle[36].velocity.y" valueReference="389" description="Velocity of parcel 36, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="particle[36].velocity.z" valueReference="390" description="Velocity of parcel 36, z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="particle[37].velocity.x" valueReference="391" description="Velocity of parcel 37, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="particle[37].velocity.y" valueReference="392" description="Velocity of parcel 37, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="particle[37].velocity.z" valueReference="393" description="Velocity of parcel 37, z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="particle[38].velocity.x" valueReference="394" description="Velocity of parcel 38, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="particle[38].velocity.y" valueReference="395" description="Velocity of parcel 38, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="particle[38].velocity.z" valueReference="396" description="Velocity of parcel 38, z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="particle[39].velocity.x" valueReference="397" description="Velocity of parcel 39, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="particle[39].velocity.y" valueReference="398" description="Velocity of parcel 39, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="particle[39].velocity.z" valueReference="399" description="Velocity of parcel 39, z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="particle[40].velocity.x" valueReference="400" description="Velocity of parcel 40, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="particle[40].velocity.y" valueReference="401" description="Velocity of parcel 40, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="particle[40].velocity.z" valueReference="402" description="Velocity of parcel 40, z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="particle[41].velocity.x" valueReference="403" description="Velocity of parcel 41, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="particle[41].velocity.y" valueReference="404" description="Velocity of parcel 41, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="particle[41].velocity.z" valueReference="405" description="Velocity of parcel 41, z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="particle[42].velocity.x" valueReference="406" description="Velocity of parcel 42, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="particle[42].velocity.y" valueReference="407" description="Velocity of parcel 42, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="particle[42].velocity.z" valueReference="408" description="Velocity of parcel 42, z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="particle[43].velocity.x" valueReference="409" description="Velocity of parcel 43, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="particle[43].velocity.y" valueReference="410" description="Velocity of parcel 43, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="particle[43].velocity.z" valueReference="411" description="Velocity of parcel 43, z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="particle[44].velocity.x" valueReference="412" description="Velocity of parcel 44, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="particle[44].velocity.y" valueReference="413" description="Velocity of parcel 44, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="particle[44].velocity.z" valueReference="414" description="Velocity of parcel 44, z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="particle[45].velocity.x" valueReference="415" description="Velocity of parcel 45, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="particle[45].velocity.y" valueReference="416" description="Velocity of parcel 45, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="particle[45].velocity.z" valueReference="417" description="Velocity of parcel 45, z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="particle[46].velocity.x" valueReference="418" description="Velocity of parcel 46, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="particle[46].velocity.y" valueReference="419" description="Velocity of parcel 46, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="particle[46].velocity.z" valueReference="420" description="Velocity of parcel 46, z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="particle[47].velocity.x" valueReference="421" description="Velocity of parcel 47, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="particle[47].velocity.y" valueReference="422" description="Velocity of parcel 47, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="particle[47].velocity.z" valueReference="423" description="Velocity of parcel 47, z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="particle[48].velocity.x" valueReference="424" description="Velocity of parcel 48, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="particle[48].velocity.y" valueReference="425" description="Velocity of parcel 48, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="particle[48].velocity.z" valueReference="426" description="Velocity of parcel 48, z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="particle[49].velocity.x" valueReference="427" description="Velocity of parcel 49, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="particle[49].velocity.y" valueReference="428" description="Velocity of parcel 49, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="particle[49].velocity.z" valueReference="429" description="Velocity of parcel 49, z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="particle[50].velocity.x" valueReference="430" description="Velocity of parcel 50, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="particle[50].velocity.y" valueReference="431" description="Velocity of parcel 50, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="particle[50].velocity.z" valueReference="432" description="Velocity of parcel 50, z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="particle[1].drag_force.x" valueReference="433" description="Drag force on one particle of parcel 1, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="particle[1].drag_force.y" valueReference="434" description="Drag force on one particle of parcel 1, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="particle[1].drag_force.z" valueReference="435" description="Drag force on one particle of parcel 1, z" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="particle[2].drag_force.x" valueReference="436" description="Drag force on one particle of parcel 2, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="particle[2].drag_force.y" valueReference="437" description="Drag force on one particle of parcel 2, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="particle[2].drag_force.z" valueReference="438" description="Drag force on one particle of parcel 2, z" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="particle[3].drag_force.x" valueReference="439" description="Drag force on one particle of parcel 3, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="particle[3].drag_force.y" valueReference="440" description="Drag force on one particle of parcel 3, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="particle[3].drag_force.z" valueReference="441" description="Drag force on one particle of parcel 3, z" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="particle[4].drag_force.x" valueReference="442" description="Drag force on one particle of parcel 4, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="particle[4].drag_force.y" valueReference="443" description="Drag force on one particle of parcel 4, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="particle[4].drag_force.z" valueReference="444" description="Drag force on one particle of parcel 4, z" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="particle[5].drag_force.x" valueReference="445" description="Drag force on one particle of parcel 5, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="particle[5].drag_force.y" valueReference="446" description="Drag force on one particle of parcel 5, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="particle[5].drag_force.z" valueReference="447" description="Drag force on one particle of parcel 5, z" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="particle[6].drag_force.x" valueReference="448" description="Drag force on one particle of parcel 6, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="particle[6].drag_force.y" valueReference="449" description="Drag force on one particle of parcel 6, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="particle[6].drag_force.z" valueReference="450" description="Drag force on one particle of parcel 6, z" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="particle[7].drag_force.x" valueReference="451" description="Drag force on one particle of parcel 7, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="particle[7].drag_force.y" valueReference="452" description="Drag force on one particle of parcel 7, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="particle[7].drag_force.z" valueReference="453" description="Drag force on one particle of parcel 7, z" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="particle[8].drag_force.x" valueReference="454" description="Drag force on one particle of parcel 8, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="particle[8].drag_force.y" valueReference="455" description="Drag force on one particle of parcel 8, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="particle[8].drag_force.z" valueReference="456" description="Drag force on one particle of parcel 8, z" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="particle[9].drag_force.x" valueReference="457" description="Drag force on one particle of parcel 9, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="particle[9].drag_force.y" valueReference="458" description="Drag force on one particle of parcel 9, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="particle[9].drag_force.z" valueReference="459" description="Drag force on one particle of parcel 9, z" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="particle[10].drag_force.x" valueReference="460" description="Drag force on one particle of parcel 10, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="particle[10].drag_force.y" valueReference="461" description="Drag force on one particle of parcel 10, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="particle[10].drag_force.z" valueReference="462" description="Drag force on one particle of parcel 10, z" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="particle[11].drag_force.x" valueReference="463" description="Drag force on one particle of parcel 11, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="particle[11].drag_force.y" valueReference="464" description="Drag force on one particle of parcel 11, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="particle[11].drag_force.z" valueReference="465" description="Drag force on one particle of parcel 11, z" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="particle[12].drag_force.x" valueReference="466" description="Drag force on one particle of parcel 12, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="particle[12].drag_force.y" valueReference="467" description="Drag force on one particle of parcel 12, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="particle[12].drag_force.z" valueReference="468" description="Drag force on one particle of parcel 12, z" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="particle[13].drag_force.x" valueReference="469" description="Drag force on one particle of parcel 13, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="particle[13].drag_force.y" valueReference="470" description="Drag force on one particle of parcel 13, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="particle[13].drag_force.z" valueReference="471" description="Drag force on one particle of parcel 13, z" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="particle[14].drag_force.x" valueReference="472" description="Drag force on one particle of parcel 14, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="particle[14].drag_force.y" valueReference="473" description="Drag force on one particle of parcel 14, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="particle[14].drag_force.z" valueReference="474" description="Drag force on one particle of parcel 14, z" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="particle[15].drag_force.x" valueReference="475" description="Drag force on one particle of parcel 15, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="particle[15].drag_force.y" valueReference="476" description="Drag force on one particle of parcel 15, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="particle[15].drag_force.z" valueReference="477" description="Drag force on one particle of parcel 15, z" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="particle[16].drag_force.x" valueReference="478" description="Drag force on one particle of parcel 16, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="particle[16].drag_force.y" valueReference="479" description="Drag force on one particle of parcel 16, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="particle[16].drag_force.z" valueReference="480" description="Drag force on one particle of parcel 16, z" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="particle[17].drag_force.x" valueReference="481" description="Drag force on one particle of parcel 17, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="particle[17].drag_force.y" valueReference="482" description="Drag force on one particle of parcel 17, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="particle[17].drag_force.z" valueReference="483" description="Drag force on one particle of parcel 17, z" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="particle[18].drag_force.x" valueReference="484" description="Drag force on one particle of parcel 18, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="particle[18].drag_force.y" valueReference="485" description="Drag force on one particle of parcel 18, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="particle[18].drag_force.z" valueReference="486" description="Drag force on one particle of parcel 18, z" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="particle[19].drag_force.x" valueReference="487" description="Drag force on one particle of parcel 19, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="particle[19].drag_force.y" valueReference="488" description="Drag force on one particle of parcel 19, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="particle[19].drag_force.z" valueReference="489" description="Drag force on one particle of parcel 19, z" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="particle[20].drag_force.x" valueReference="490" description="Drag force on one particle of parcel 20, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="particle[20].drag_force.y" valueReference="491" description="Drag force on one particle of parcel 20, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="particle[20].drag_force.z" valueReference="492" description="Drag force on one particle of parcel 20, z" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="particle[21].drag_force.x" valueReference="493" description="Drag force on one particle of parcel 21, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="particle[21].drag_force.y" valueReference="494" description="Drag force on one particle of parcel 21, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="particle[21].drag_force.z" valueReference="495" description="Drag force on one particle of parcel 21, z" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="particle[22].drag_force.x" valueReference="496" description="Drag force on one particle of parcel 22, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="particle[22].drag_force.y" valueReference="497" description="Drag force on one particle of parcel 22, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="particle[22].drag_force.z" valueReference="498" description="Drag force on one particle of parcel 22, z" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="particle[23].drag_force.x" valueReference="499" description="Drag force on one particle of parcel 23, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="particle[23].drag_force.y" valueReference="500" description="Drag force on one particle of parcel 23, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="particle[23].drag_force.z" valueReference="501" description="Drag force on one particle of parcel 23, z" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="particle[24].drag_force.x" valueReference="502" description="Drag force on one particle of parcel 24, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="particle[24].drag_force.y" valueReference="503" description="Drag force on one particle of parcel 24, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="particle[24].drag_force.z" valueReference="504" description="Drag force on one particle of parcel 24, z" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="particle[25].drag_force.x" valueReference="505" description="Drag force on one particle of parcel 25, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="particle[25].drag_force.y" valueReference="506" description="Drag force on one particle of parcel 25, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="particle[25].drag_force.z" valueReference="507" description="Drag force on one particle of parcel 25, z" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="particle[26].drag_force.x" valueReference="508" description="Drag force on one particle of parcel 26, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="particle[26].drag_force.y" valueReference="509" description="Drag force on one particle of parcel 26, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="particle[26].drag_force.z" valueReference="510" description="Drag force on one particle of parcel 26, z" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="particle[27].drag_force.x" valueReference="511" description="Drag force on one particle of parcel 27, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="particle[27].drag_force.y" valueReference="512" description="Drag force on one particle of parcel 27, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="particle[27].drag_force.z" valueReference="513" description="Drag force on one particle of parcel 27, z" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="particle[28].drag_force.x" valueReference="514" description="Drag force on one particle of parcel 28, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="particle[28].drag_force.y" valueReference="515" description="Drag force on one particle of parcel 28, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="particle[28].drag_force.z" valueReference="516" description="Drag force on one particle of parcel 28, z" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="particle[29].drag_force.x" valueReference="517" description="Drag force on one particle of parcel 29, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="particle[29].drag_force.y" valueReference="518" description="Drag force on one particle of parcel 29, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="particle[29].drag_force.z" valueReference="519" description="Drag force on one particle of parcel 29, z" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="particle[30].drag_force.x" valueReference="520" description="Drag force on one particle of parcel 30, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="particle[30].drag_force.y" valueReference="521" description="Drag force on one particle of parcel 30, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="particle[30].drag_force.z" valueReference="522" description="Drag force on one particle of parcel 30, z" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="particle[31].drag_force.x" valueReference="523" description="Drag force on one particle of parcel 31, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="particle[31].drag_force.y" valueReference="524" description="Drag force on one particle of parcel 31, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="particle[31].drag_force.z" valueReference="525" description="Drag force on one particle of parcel 31, z" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="particle[32].drag_force.x" valueReference="526" description="Drag force on one particle of parcel 32, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="particle[32].drag_force.y" valueReference="527" description="Drag force on one particle of parcel 32, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="particle[32].drag_force.z" valueReference="528" description="Drag force on one particle of parcel 32, z" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="particle[33].drag_force.x" valueReference="529" description="Drag force on one particle of parcel 33, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="particle[33].drag_force.y" valueReference="530" description="Drag force on one particle of parcel 33, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="particle[33].drag_force.z" valueReference="531" description="Drag force on one particle of parcel 33, z" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="particle[34].drag_force.x" valueReference="532" description="Drag force on one particle of parcel 34, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="particle[34].drag_force.y" valueReference="533" description="Drag force on one particle of parcel 34, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="particle[34].drag_force.z" valueReference="534" description="Drag force on one particle of parcel 34, z" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="particle[35].drag_force.x" valueReference="535" description="Drag force on one particle of parcel 35, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="particle[35].drag_force.y" valueReference="536" description="Drag force on one particle of parcel 35, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="particle[35].drag_force.z" valueReference="537" description="Drag force on one particle of parcel 35, z" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="particle[36].drag_force.x" valueReference="538" description="Drag force on one particle of parcel 36, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="particle[36].drag_force.y" valueReference="539" description="Drag force on one particle of parcel 36, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="particle[36].drag_force.z" valueReference="540" description="Drag force on one particle of parcel 36, z" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="particle[37].drag_force.x" valueReference="541" description="Drag force on one particle of parcel 37, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="particle[37].drag_force.y" valueReference="542" description="Drag force on one particle of parcel 37, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="particle[37].drag_force.z" valueReference="543" description="Drag force on one particle of parcel 37, z" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="particle[38].drag_force.x" valueReference="544" description="Drag force on one particle of parcel 38, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="particle[38].drag_force.y" valueReference="545" description="Drag force on one particle of parcel 38, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="particle[38].drag_force.z" valueReference="546" description="Drag force on one particle of parcel 38, z" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="particle[39].drag_force.x" valueReference="547" description="Drag force on one particle of parcel 39, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="particle[39].drag_force.y" valueReference="548" description="Drag force on one particle of parcel 39, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="particle[39].drag_force.z" valueReference="549" description="Drag force on one particle of parcel 39, z" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="particle[40].drag_force.x" valueReference="550" description="Drag force on one particle of parcel 40, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="particle[40].drag_force.y" valueReference="551" description="Drag force on one particle of parcel 40, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="particle[40].drag_force.z" valueReference="552" description="Drag force on one particle of parcel 40, z" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="particle[41].drag_force.x" valueReference="553" description="Drag force on one particle of parcel 41, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="particle[41].drag_force.y" valueReference="554" description="Drag force on one particle of parcel 41, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="particle[41].drag_force.z" valueReference="555" description="Drag force on one particle of parcel 41, z" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="particle[42].drag_force.x" valueReference="556" description="Drag force on one particle of parcel 42, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="particle[42].drag_force.y" valueReference="557" description="Drag force on one particle of parcel 42, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="particle[42].drag_force.z" valueReference="558" description="Drag force on one particle of parcel 42, z" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="particle[43].drag_force.x" valueReference="559" description="Drag force on one particle of parcel 43, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="particle[43].drag_force.y" valueReference="560" description="Drag force on one particle of parcel 43, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="particle[43].drag_force.z" valueReference="561" description="Drag force on one particle of parcel 43, z" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="particle[44].drag_force.x" valueReference="562" description="Drag force on one particle of parcel 44, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="particle[44].drag_force.y" valueReference="563" description="Drag force on one particle of parcel 44, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="particle[44].drag_force.z" valueReference="564" description="Drag force on one particle of parcel 44, z" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="particle[45].drag_force.x" valueReference="565" description="Drag force on one particle of parcel 45, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="particle[45].drag_force.y" valueReference="566" description="Drag force on one particle of parcel 45, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="particle[45].drag_force.z" valueReference="567" description="Drag force on one particle of parcel 45, z" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="particle[46].drag_force.x" valueReference="568" description="Drag force on one particle of parcel 46, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="particle[46].drag_force.y" valueReference="569" description="Drag force on one particle of parcel 46, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="particle[46].drag_force.z" valueReference="570" description="Drag force on one particle of parcel 46, z" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="particle[47].drag_force.x" valueReference="571" description="Drag force on one particle of parcel 47, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="particle[47].drag_force.y" valueReference="572" description="Drag force on one particle of parcel 47, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="particle[47].drag_force.z" valueReference="573" description="Drag force on one particle of parcel 47, z" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="particle[48].drag_force.x" valueReference="574" description="Drag force on one particle of parcel 48, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="particle[48].drag_force.y" valueReference="575" description="Drag force on one particle of parcel 48, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="particle[48].drag_force.z" valueReference="576" description="Drag force on one particle of parcel 48, z" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="particle[49].drag_force.x" valueReference="577" description="Drag force on one particle of parcel 49, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="particle[49].drag_force.y" valueReference="578" description="Drag force on one particle of parcel 49, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="particle[49].drag_force.z" valueReference="579" description="Drag force on one particle of parcel 49, z" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="particle[50].drag_force.x" valueReference="580" description="Drag force on one particle of parcel 50, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="particle[50].drag_force.y" valueReference="581" description="Drag force on one particle of parcel 50, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="particle[50].drag_force.z" valueReference="582" description="Drag force on one particle of parcel 50, z" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="particle[1].reynolds" valueReference="583" description="Reynolds number of parcel 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="1" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[2].reynolds" valueReference="584" description="Reynolds number of parcel 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="1" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[3].reynolds" valueReference="585" description="Reynolds number of parcel 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="1" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[4].reynolds" valueReference="586" description="Reynolds number of parcel 4" causality="output" variability="continuous" initial="calculated">
      <Real unit="1" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[5].reynolds" valueReference="587" description="Reynolds number of parcel 5" causality="output" variability="continuous" initial="calculated">
      <Real unit="1" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[6].reynolds" valueReference="588" description="Reynolds number of parcel 6" causality="output" variability="continuous" initial="calculated">
      <Real unit="1" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[7].reynolds" valueReference="589" description="Reynolds number of parcel 7" causality="output" variability="continuous" initial="calculated">
      <Real unit="1" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[8].reynolds" valueReference="590" description="Reynolds number of parcel 8" causality="output" variability="continuous" initial="calculated">
      <Real unit="1" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[9].reynolds" valueReference="591" description="Reynolds number of parcel 9" causality="output" variability="continuous" initial="calculated">
      <Real unit="1" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[10].reynolds" valueReference="592" description="Reynolds number of parcel 10" causality="output" variability="continuous" initial="calculated">
      <Real unit="1" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[11].reynolds" valueReference="593" description="Reynolds number of parcel 11" causality="output" variability="continuous" initial="calculated">
      <Real unit="1" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[12].reynolds" valueReference="594" description="Reynolds number of parcel 12" causality="output" variability="continuous" initial="calculated">
      <Real unit="1" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[13].reynolds" valueReference="595" description="Reynolds number of parcel 13" causality="output" variability="continuous" initial="calculated">
      <Real unit="1" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[14].reynolds" valueReference="596" description="Reynolds number of parcel 14" causality="output" variability="continuous" initial="calculated">
      <Real unit="1" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[15].reynolds" valueReference="597" description="Reynolds number of parcel 15" causality="output" variability="continuous" initial="calculated">
      <Real unit="1" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[16].reynolds" valueReference="598" description="Reynolds number of parcel 16" causality="output" variability="continuous" initial="calculated">
      <Real unit="1" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[17].reynolds" valueReference="599" description="Reynolds number of parcel 17" causality="output" variability="continuous" initial="calculated">
      <Real unit="1" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[18].reynolds" valueReference="600" description="Reynolds number of parcel 18" causality="output" variability="continuous" initial="calculated">
      <Real unit="1" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[19].reynolds" valueReference="601" description="Reynolds number of parcel 19" causality="output" variability="continuous" initial="calculated">
      <Real unit="1" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[20].reynolds" valueReference="602" description="Reynolds number of parcel 20" causality="output" variability="continuous" initial="calculated">
      <Real unit="1" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[21].reynolds" valueReference="603" description="Reynolds number of parcel 21" causality="output" variability="continuous" initial="calculated">
      <Real unit="1" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[22].reynolds" valueReference="604" description="Reynolds number of parcel 22" causality="output" variability="continuous" initial="calculated">
      <Real unit="1" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[23].reynolds" valueReference="605" description="Reynolds number of parcel 23" causality="output" variability="continuous" initial="calculated">
      <Real unit="1" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[24].reynolds" valueReference="606" description="Reynolds number of parcel 24" causality="output" variability="continuous" initial="calculated">
      <Real unit="1" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[25].reynolds" valueReference="607" description="Reynolds number of parcel 25" causality="output" variability="continuous" initial="calculated">
      <Real unit="1" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[26].reynolds" valueReference="608" description="Reynolds number of parcel 26" causality="output" variability="continuous" initial="calculated">
      <Real unit="1" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[27].reynolds" valueReference="609" description="Reynolds number of parcel 27" causality="output" variability="continuous" initial="calculated">
      <Real unit="1" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[28].reynolds" valueReference="610" description="Reynolds number of parcel 28" causality="output" variability="continuous" initial="calculated">
      <Real unit="1" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[29].reynolds" valueReference="611" description="Reynolds number of parcel 29" causality="output" variability="continuous" initial="calculated">
      <Real unit="1" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[30].reynolds" valueReference="612" description="Reynolds number of parcel 30" causality="output" variability="continuous" initial="calculated">
      <Real unit="1" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[31].reynolds" valueReference="613" description="Reynolds number of parcel 31" causality="output" variability="continuous" initial="calculated">
      <Real unit="1" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[32].reynolds" valueReference="614" description="Reynolds number of parcel 32" causality="output" variability="continuous" initial="calculated">
      <Real unit="1" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[33].reynolds" valueReference="615" description="Reynolds number of parcel 33" causality="output" variability="continuous" initial="calculated">
      <Real unit="1" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[34].reynolds" valueReference="616" description="Reynolds number of parcel 34" causality="output" variability="continuous" initial="calculated">
      <Real unit="1" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[35].reynolds" valueReference="617" description="Reynolds number of parcel 35" causality="output" variability="continuous" initial="calculated">
      <Real unit="1" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[36].reynolds" valueReference="618" description="Reynolds number of parcel 36" causality="output" variability="continuous" initial="calculated">
      <Real unit="1" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[37].reynolds" valueReference="619" description="Reynolds number of parcel 37" causality="output" variability="continuous" initial="calculated">
      <Real unit="1" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[38].reynolds" valueReference="620" description="Reynolds number of parcel 38" causality="output" variability="continuous" initial="calculated">
      <Real unit="1" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[39].reynolds" valueReference="621" description="Reynolds number of parcel 39" causality="output" variability="continuous" initial="calculated">
      <Real unit="1" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[40].reynolds" valueReference="622" description="Reynolds number of parcel 40" causality="output" variability="continuous" initial="calculated">
      <Real unit="1" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[41].reynolds" valueReference="623" description="Reynolds number of parcel 41" causality="output" variability="continuous" initial="calculated">
      <Real unit="1" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[42].reynolds" valueReference="624" description="Reynolds number of parcel 42" causality="output" variability="continuous" initial="calculated">
      <Real unit="1" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[43].reynolds" valueReference="625" description="Reynolds number of parcel 43" causality="output" variability="continuous" initial="calculated">
      <Real unit="1" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[44].reynolds" valueReference="626" description="Reynolds number of parcel 44" causality="output" variability="continuous" initial="calculated">
      <Real unit="1" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[45].reynolds" valueReference="627" description="Reynolds number of parcel 45" causality="output" variability="continuous" initial="calculated">
      <Real unit="1" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[46].reynolds" valueReference="628" description="Reynolds number of parcel 46" causality="output" variability="continuous" initial="calculated">
      <Real unit="1" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[47].reynolds" valueReference="629" description="Reynolds number of parcel 47" causality="output" variability="continuous" initial="calculated">
      <Real unit="1" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[48].reynolds" valueReference="630" description="Reynolds number of parcel 48" causality="output" variability="continuous" initial="calculated">
      <Real unit="1" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[49].reynolds" valueReference="631" description="Reynolds number of parcel 49" causality="output" variability="continuous" initial="calculated">
      <Real unit="1" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="particle[50].reynolds" valueReference="632" description="Reynolds number of parcel 50" causality="output" variability="continuous" initial="calculated">
      <Real unit="1" min="0.0"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="20" dependencies=""/>
      <Unknown index="21" dependencies=""/>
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
      <Unknown index="32" dependencies="1 2 3 4 5"/>
      <Unknown index="33" dependencies=""/>
      <Unknown index="134" dependencies=""/>
      <Unknown index="135" dependencies=""/>
      <Unknown index="136" dependencies=""/>
      <Unknown index="137" dependencies=""/>
      <Unknown index="138" dependencies=""/>
      <Unknown index="139" dependencies=""/>
      <Unknown index="140" dependencies=""/>
      <Unknown index="141" dependencies=""/>
      <Unknown index="142" dependencies=""/>
      <Unknown index="143" dependencies=""/>
      <Unknown index="144" dependencies=""/>
      <Unknown index="145" dependencies=""/>
      <Unknown index="146" dependencies=""/>
      <Unknown index="147" dependencies=""/>
      <Unknown index="148" dependencies=""/>
      <Unknown index="149" dependencies=""/>
      <Unknown index="150" dependencies=""/>
      <Unknown index="151" dependencies=""/>
      <Unknown index="152" dependencies=""/>
      <Unknown index="153" dependencies=""/>
      <Unknown index="154" dependencies=""/>
      <Unknown index="155" dependencies=""/>
      <Unknown index="156" dependencies=""/>
      <Unknown index="157" dependencies=""/>
      <Unknown index="158" dependencies=""/>
      <Unknown index="159" dependencies=""/>
      <Unknown index="160" dependencies=""/>
      <Unknown index="161" dependencies=""/>
      <Unknown index="162" dependencies=""/>
      <Unknown index="163" dependencies=""/>
      <Unknown index="164" dependencies=""/>
      <Unknown index="165" dependencies=""/>
      <Unknown index="166" dependencies=""/>
      <Unknown index="167" dependencies=""/>
      <Unknown index="168" dependencies=""/>
      <Unknown index="169" dependencies=""/>
      <Unknown index="170" dependencies=""/>
      <Unknown index="171" dependencies=""/>
      <Unknown index="172" dependencies=""/>
      <Unknown index="173" dependencies=""/>
      <Unknown index="174" dependencies=""/>
      <Unknown index="175" dependencies=""/>
      <Unknown index="176" dependencies=""/>
      <Unknown index="177" dependencies=""/>
      <Unknown index="178" dependencies=""/>
      <Unknown index="179" dependencies=""/>
      <Unknown index="180" dependencies=""/>
      <Unknown index="181" dependencies=""/>
      <Unknown index="182" dependencies=""/>
      <Unknown index="183" dependencies=""/>
      <Unknown index="184" dependencies=""/>
      <Unknown index="185" dependencies=""/>
      <Unknown index="186" dependencies=""/>
      <Unknown index="187" dependencies=""/>
      <Unknown index="188" dependencies=""/>
      <Unknown index="189" dependencies=""/>
      <Unknown index="190" dependencies=""/>
      <Unknown index="191" dependencies=""/>
      <Unknown index="192" dependencies=""/>
      <Unknown index="193" dependencies=""/>
      <Unknown index="194" dependencies=""/>
      <Unknown index="195" dependencies=""/>
      <Unknown index="196" dependencies=""/>
      <Unknown index="197" dependencies=""/>
      <Unknown index="198" dependencies=""/>
      <Unknown index="199" dependencies=""/>
      <Unknown index="200" dependencies=""/>
      <Unknown index="201" dependencies=""/>
      <Unknown index="202" dependencies=""/>
      <Unknown index="203" dependencies=""/>
      <Unknown index="204" dependencies=""/>
      <Unknown index="205" dependencies=""/>
      <Unknown index="206" dependencies=""/>
      <Unknown index="207" dependencies=""/>
      <Unknown index="208" dependencies=""/>
      <Unknown index="209" dependencies=""/>
      <Unknown index="210" dependencies=""/>
      <Unknown index="211" dependencies=""/>
      <Unknown index="212" dependencies=""/>
      <Unknown index="213" dependencies=""/>
      <Unknown index="214" dependencies=""/>
      <Unknown index="215" dependencies=""/>
      <Unknown index="216" dependencies=""/>
      <Unknown index="217" dependencies=""/>
      <Unknown index="218" dependencies=""/>
      <Unknown index="219" dependencies=""/>
      <Unknown index="220" dependencies=""/>
      <Unknown index="221" dependencies=""/>
      <Unknown index="222" dependencies=""/>
      <Unknown index="223" dependencies=""/>
      <Unknown index="224" dependencies=""/>
      <Unknown index="225" dependencies=""/>
      <Unknown index="226" dependencies=""/>
      <Unknown index="227" dependencies=""/>
      <Unknown index="228" dependencies=""/>
      <Unknown index="229" dependencies=""/>
      <Unknown index="230" dependencies=""/>
      <Unknown index="231" dependencies=""/>
      <Unknown index="232" dependencies=""/>
      <Unknown index="233" dependencies=""/>
      <Unknown index="234" dependencies=""/>
      <Unknown index="235" dependencies=""/>
      <Unknown index="236" dependencies=""/>
      <Unknown index="237" dependencies=""/>
      <Unknown index="238" dependencies=""/>
      <Unknown index="239" dependencies=""/>
      <Unknown index="240" dependencies=""/>
      <Unknown index="241" dependencies=""/>
      <Unknown index="242" dependencies=""/>
      <Unknown index="243" dependencies=""/>
      <Unknown index="244" dependencies=""/>
      <Unknown index="245" dependencies=""/>
      <Unknown index="246" dependencies=""/>
      <Unknown index="247" dependencies=""/>
      <Unknown index="248" dependencies=""/>
      <Unknown index="249" dependencies=""/>
      <Unknown index="250" dependencies=""/>
      <Unknown index="251" dependencies=""/>
      <Unknown index="252" dependencies=""/>
      <Unknown index="253" dependencies=""/>
      <Unknown index="254" dependencies=""/>
      <Unknown index="255" dependencies=""/>
      <Unknown index="256" dependencies=""/>
      <Unknown index="257" dependencies=""/>
      <Unknown index="258" dependencies=""/>
      <Unknown index="259" dependencies=""/>
      <Unknown index="260" dependencies=""/>
      <Unknown index="261" dependencies=""/>
      <Unknown index="262" dependencies=""/>
      <Unknown index="263" dependencies=""/>
      <Unknown index="264" dependencies=""/>
      <Unknown index="265" dependencies=""/>
      <Unknown index="266" dependencies=""/>
      <Unknown index="267" dependencies=""/>
      <Unknown index="268" dependencies=""/>
      <Unknown index="269" dependencies=""/>
      <Unknown index="270" dependencies=""/>
      <Unknown index="271" dependencies=""/>
      <Unknown index="272" dependencies=""/>
      <Unknown index="273" dependencies=""/>
      <Unknown index="274" dependencies=""/>
      <Unknown index="275" dependencies=""/>
      <Unknown index="276" dependencies=""/>
      <Unknown index="277" dependencies=""/>
      <Unknown index="278" dependencies=""/>
      <Unknown index="279" dependencies=""/>
      <Unknown index="280" dependencies=""/>
      <Unknown index="281" dependencies=""/>
      <Unknown index="282" dependencies=""/>
      <Unknown index="283" dependencies=""/>
      <Unknown index="284" dependencies=""/>
      <Unknown index="285" dependencies=""/>
      <Unknown index="286" dependencies=""/>
      <Unknown index="287" dependencies=""/>
      <Unknown index="288" dependencies=""/>
      <Unknown index="289" dependencies=""/>
      <Unknown index="290" dependencies=""/>
      <Unknown index="291" dependencies=""/>
      <Unknown index="292" dependencies=""/>
      <Unknown index="293" dependencies=""/>
      <Unknown index="294" dependencies=""/>
      <Unknown index="295" dependencies=""/>
      <Unknown index="296" dependencies=""/>
      <Unknown index="297" dependencies=""/>
      <Unknown index="298" dependencies=""/>
      <Unknown index="299" dependencies=""/>
      <Unknown index="300" dependencies=""/>
      <Unknown index="301" dependencies=""/>
      <Unknown index="302" dependencies=""/>
      <Unknown index="303" dependencies=""/>
      <Unknown index="304" dependencies=""/>
      <Unknown index="305" dependencies=""/>
      <Unknown index="306" dependencies=""/>
      <Unknown index="307" dependencies=""/>
      <Unknown index="308" dependencies=""/>
      <Unknown index="309" dependencies=""/>
      <Unknown index="310" dependencies=""/>
      <Unknown index="311" dependencies=""/>
      <Unknown index="312" dependencies=""/>
      <Unknown index="313" dependencies=""/>
      <Unknown index="314" dependencies=""/>
      <Unknown index="315" dependencies=""/>
      <Unknown index="316" dependencies=""/>
      <Unknown index="317" dependencies=""/>
      <Unknown index="318" dependencies=""/>
      <Unknown index="319" dependencies=""/>
      <Unknown index="320" dependencies=""/>
      <Unknown index="321" dependencies=""/>
      <Unknown index="322" dependencies=""/>
      <Unknown index="323" dependencies=""/>
      <Unknown index="324" dependencies=""/>
      <Unknown index="325" dependencies=""/>
      <Unknown index="326" dependencies=""/>
      <Unknown index="327" dependencies=""/>
      <Unknown index="328" dependencies=""/>
      <Unknown index="329" dependencies=""/>
      <Unknown index="330" dependencies=""/>
      <Unknown index="331" dependencies=""/>
      <Unknown index="332" dependencies=""/>
      <Unknown index="333" dependencies=""/>
      <Unknown index="334" dependencies=""/>
      <Unknown index="335" dependencies=""/>
      <Unknown index="336" dependencies=""/>
      <Unknown index="337" dependencies=""/>
      <Unknown index="338" dependencies=""/>
      <Unknown index="339" dependencies=""/>
      <Unknown index="340" dependencies=""/>
      <Unknown index="341" dependencies=""/>
      <Unknown index="342" dependencies=""/>
      <Unknown index="343" dependencies=""/>
      <Unknown index="344" dependencies=""/>
      <Unknown index="345" dependencies=""/>
      <Unknown index="346" dependencies=""/>
      <Unknown index="347" dependencies=""/>
      <Unknown index="348" dependencies=""/>
      <Unknown index="349" dependencies=""/>
      <Unknown index="350" dependencies=""/>
      <Unknown index="351" dependencies=""/>
      <Unknown index="352" dependencies=""/>
      <Unknown index="353" dependencies=""/>
      <Unknown index="354" dependencies=""/>
      <Unknown index="355" dependencies=""/>
      <Unknown index="356" dependencies=""/>
      <Unknown index="357" dependencies=""/>
      <Unknown index="358" dependencies=""/>
      <Unknown index="359" dependencies=""/>
      <Unknown index="360" dependencies=""/>
      <Unknown index="361" dependencies=""/>
      <Unknown index="362" dependencies=""/>
      <Unknown index="363" dependencies=""/>
      <Unknown index="364" dependencies=""/>
      <Unknown index="365" dependencies=""/>
      <Unknown index="366" dependencies=""/>
      <Unknown index="367" dependencies=""/>
      <Unknown index="368" dependencies=""/>
      <Unknown index="369" dependencies=""/>
      <Unknown index="370" dependencies=""/>
      <Unknown index="371" dependencies=""/>
      <Unknown index="372" dependencies=""/>
      <Unknown index="373" dependencies=""/>
      <Unknown index="374" dependencies=""/>
      <Unknown index="375" dependencies=""/>
      <Unknown index="376" dependencies=""/>
      <Unknown index="377" dependencies=""/>
      <Unknown index="378" dependencies=""/>
      <Unknown index="379" dependencies=""/>
      <Unknown index="380" dependencies=""/>
      <Unknown index="381" dependencies=""/>
      <Unknown index="382" dependencies=""/>
      <Unknown index="383" dependencies=""/>
      <Unknown index="384" dependencies=""/>
      <Unknown index="385" dependencies=""/>
      <Unknown index="386" dependencies=""/>
      <Unknown index="387" dependencies=""/>
      <Unknown index="388" dependencies=""/>
      <Unknown index="389" dependencies=""/>
      <Unknown index="390" dependencies=""/>
      <Unknown index="391" dependencies=""/>
      <Unknown index="392" dependencies=""/>
      <Unknown index="393" dependencies=""/>
      <Unknown index="394" dependencies=""/>
      <Unknown index="395" dependencies=""/>
      <Unknown index="396" dependencies=""/>
      <Unknown index="397" dependencies=""/>
      <Unknown index="398" dependencies=""/>
      <Unknown index="399" dependencies=""/>
      <Unknown index="400" dependencies=""/>
      <Unknown index="401" dependencies=""/>
      <Unknown index="402" dependencies=""/>
      <Unknown index="403" dependencies=""/>
      <Unknown index="404" dependencies=""/>
      <Unknown index="405" dependencies=""/>
      <Unknown index="406" dependencies=""/>
      <Unknown index="407" dependencies=""/>
      <Unknown index="408" dependencies=""/>
      <Unknown index="409" dependencies=""/>
      <Unknown index="410" dependencies=""/>
      <Unknown index="411" dependencies=""/>
      <Unknown index="412" dependencies=""/>
      <Unknown index="413" dependencies=""/>
      <Unknown index="414" dependencies=""/>
      <Unknown index="415" dependencies=""/>
      <Unknown index="416" dependencies=""/>
      <Unknown index="417" dependencies=""/>
      <Unknown index="418" dependencies=""/>
      <Unknown index="419" dependencies=""/>
      <Unknown index="420" dependencies=""/>
      <Unknown index="421" dependencies=""/>
      <Unknown index="422" dependencies=""/>
      <Unknown index="423" dependencies=""/>
      <Unknown index="424" dependencies=""/>
      <Unknown index="425" dependencies=""/>
      <Unknown index="426" dependencies=""/>
      <Unknown index="427" dependencies=""/>
      <Unknown index="428" dependencies=""/>
      <Unknown index="429" dependencies=""/>
      <Unknown index="430" dependencies=""/>
      <Unknown index="431" dependencies=""/>
      <Unknown index="432" dependencies=""/>
      <Unknown index="433" dependencies=""/>
      <Unknown index="434" dependencies="1 2 3 4 5"/>
      <Unknown index="435" dependencies="1 2 3 4 5"/>
      <Unknown index="436" dependencies="1 2 3 4 5"/>
      <Unknown index="437" dependencies="1 2 3 4 5"/>
      <Unknown index="438" dependencies="1 2 3 4 5"/>
      <Unknown index="439" dependencies="1 2 3 4 5"/>
      <Unknown index="440" dependencies="1 2 3 4 5"/>
      <Unknown index="441" dependencies="1 2 3 4 5"/>
      <Unknown index="442" dependencies="1 2 3 4 5"/>
      <Unknown index="443" dependencies="1 2 3 4 5"/>
      <Unknown index="444" dependencies="1 2 3 4 5"/>
      <Unknown index="445" dependencies="1 2 3 4 5"/>
      <Unknown index="446" dependencies="1 2 3 4 5"/>
      <Unknown index="447" dependencies="1 2 3 4 5"/>
      <Unknown index="448" dependencies="1 2 3 4 5"/>
      <Unknown index="449" dependencies="1 2 3 4 5"/>
      <Unknown index="450" dependencies="1 2 3 4 5"/>
      <Unknown index="451" dependencies="1 2 3 4 5"/>
      <Unknown index="452" dependencies="1 2 3 4 5"/>
      <Unknown index="453" dependencies="1 2 3 4 5"/>
      <Unknown index="454" dependencies="1 2 3 4 5"/>
      <Unknown index="455" dependencies="1 2 3 4 5"/>
      <Unknown index="456" dependencies="1 2 3 4 5"/>
      <Unknown index="457" dependencies="1 2 3 4 5"/>
      <Unknown index="458" dependencies="1 2 3 4 5"/>
      <Unknown index="459" dependencies="1 2 3 4 5"/>
      <Unknown index="460" dependencies="1 2 3 4 5"/>
      <Unknown index="461" dependencies="1 2 3 4 5"/>
      <Unknown index="462" dependencies="1 2 3 4 5"/>
      <Unknown index="463" dependencies="1 2 3 4 5"/>
      <Unknown index="464" dependencies="1 2 3 4 5"/>
      <Unknown index="465" dependencies="1 2 3 4 5"/>
      <Unknown index="466" dependencies="1 2 3 4 5"/>
      <Unknown index="467" dependencies="1 2 3 4 5"/>
      <Unknown index="468" dependencies="1 2 3 4 5"/>
      <Unknown index="469" dependencies="1 2 3 4 5"/>
      <Unknown index="470" dependencies="1 2 3 4 5"/>
      <Unknown index="471" dependencies="1 2 3 4 5"/>
      <Unknown index="472" dependencies="1 2 3 4 5"/>
      <Unknown index="473" dependencies="1 2 3 4 5"/>
      <Unknown index="474" dependencies="1 2 3 4 5"/>
      <Unknown index="475" dependencies="1 2 3 4 5"/>
      <Unknown index="476" dependencies="1 2 3 4 5"/>
      <Unknown index="477" dependencies="1 2 3 4 5"/>
      <Unknown index="478" dependencies="1 2 3 4 5"/>
      <Unknown index="479" dependencies="1 2 3 4 5"/>
      <Unknown index="480" dependencies="1 2 3 4 5"/>
      <Unknown index="481" dependencies="1 2 3 4 5"/>
      <Unknown index="482" dependencies="1 2 3 4 5"/>
      <Unknown index="483" dependencies="1 2 3 4 5"/>
      <Unknown index="484" dependencies="1 2 3 4 5"/>
      <Unknown index="485" dependencies="1 2 3 4 5"/>
      <Unknown index="486" dependencies="1 2 3 4 5"/>
      <Unknown index="487" dependencies="1 2 3 4 5"/>
      <Unknown index="488" dependencies="1 2 3 4 5"/>
      <Unknown index="489" dependencies="1 2 3 4 5"/>
      <Unknown index="490" dependencies="1 2 3 4 5"/>
      <Unknown index="491" dependencies="1 2 3 4 5"/>
      <Unknown index="492" dependencies="1 2 3 4 5"/>
      <Unknown index="493" dependencies="1 2 3 4 5"/>
      <Unknown index="494" dependencies="1 2 3 4 5"/>
      <Unknown index="495" dependencies="1 2 3 4 5"/>
      <Unknown index="496" dependencies="1 2 3 4 5"/>
      <Unknown index="497" dependencies="1 2 3 4 5"/>
      <Unknown index="498" dependencies="1 2 3 4 5"/>
      <Unknown index="499" dependencies="1 2 3 4 5"/>
      <Unknown index="500" dependencies="1 2 3 4 5"/>
      <Unknown index="501" dependencies="1 2 3 4 5"/>
      <Unknown index="502" dependencies="1 2 3 4 5"/>
      <Unknown index="503" dependencies="1 2 3 4 5"/>
      <Unknown index="504" dependencies="1 2 3 4 5"/>
      <Unknown index="505" dependencies="1 2 3 4 5"/>
      <Unknown index="506" dependencies="1 2 3 4 5"/>
      <Unknown index="507" dependencies="1 2 3 4 5"/>
      <Unknown index="508" dependencies="1 2 3 4 5"/>
      <Unknown index="509" dependencies="1 2 3 4 5"/>
      <Unknown index="510" dependencies="1 2 3 4 5"/>
      <Unknown index="511" dependencies="1 2 3 4 5"/>
      <Unknown index="512" dependencies="1 2 3 4 5"/>
      <Unknown index="513" dependencies="1 2 3 4 5"/>
      <Unknown index="514" dependencies="1 2 3 4 5"/>
      <Unknown index="515" dependencies="1 2 3 4 5"/>
      <Unknown index="516" dependencies="1 2 3 4 5"/>
      <Unknown index="517" dependencies="1 2 3 4 5"/>
      <Unknown index="518" dependencies="1 2 3 4 5"/>
      <Unknown index="519" dependencies="1 2 3 4 5"/>
      <Unknown index="520" dependencies="1 2 3 4 5"/>
      <Unknown index="521" dependencies="1 2 3 4 5"/>
      <Unknown index="522" dependencies="1 2 3 4 5"/>
      <Unknown index="523" dependencies="1 2 3 4 5"/>
      <Unknown index="524" dependencies="1 2 3 4 5"/>
      <Unknown index="525" dependencies="1 2 3 4 5"/>
      <Unknown index="526" dependencies="1 2 3 4 5"/>
      <Unknown index="527" dependencies="1 2 3 4 5"/>
      <Unknown index="528" dependencies="1 2 3 4 5"/>
      <Unknown index="529" dependencies="1 2 3 4 5"/>
      <Unknown index="530" dependencies="1 2 3 4 5"/>
      <Unknown index="531" dependencies="1 2 3 4 5"/>
      <Unknown index="532" dependencies="1 2 3 4 5"/>
      <Unknown index="533" dependencies="1 2 3 4 5"/>
      <Unknown index="534" dependencies="1 2 3 4 5"/>
      <Unknown index="535" dependencies="1 2 3 4 5"/>
      <Unknown index="536" dependencies="1 2 3 4 5"/>
      <Unknown index="537" dependencies="1 2 3 4 5"/>
      <Unknown index="538" dependencies="1 2 3 4 5"/>
      <Unknown index="539" dependencies="1 2 3 4 5"/>
      <Unknown index="540" dependencies="1 2 3 4 5"/>
      <Unknown index="541" dependencies="1 2 3 4 5"/>
      <Unknown index="542" dependencies="1 2 3 4 5"/>
      <Unknown index="543" dependencies="1 2 3 4 5"/>
      <Unknown index="544" dependencies="1 2 3 4 5"/>
      <Unknown index="545" dependencies="1 2 3 4 5"/>
      <Unknown index="546" dependencies="1 2 3 4 5"/>
      <Unknown index="547" dependencies="1 2 3 4 5"/>
      <Unknown index="548" dependencies="1 2 3 4 5"/>
      <Unknown index="549" dependencies="1 2 3 4 5"/>
      <Unknown index="550" dependencies="1 2 3 4 5"/>
      <Unknown index="551" dependencies="1 2 3 4 5"/>
      <Unknown index="552" dependencies="1 2 3 4 5"/>
      <Unknown index="553" dependencies="1 2 3 4 5"/>
      <Unknown index="554" dependencies="1 2 3 4 5"/>
      <Unknown index="555" dependencies="1 2 3 4 5"/>
      <Unknown index="556" dependencies="1 2 3 4 5"/>
      <Unknown index="557" dependencies="1 2 3 4 5"/>
      <Unknown index="558" dependencies="1 2 3 4 5"/>
      <Unknown index="559" dependencies="1 2 3 4 5"/>
      <Unknown index="560" dependencies="1 2 3 4 5"/>
      <Unknown index="561" dependencies="1 2 3 4 5"/>
      <Unknown index="562" dependencies="1 2 3 4 5"/>
      <Unknown index="563" dependencies="1 2 3 4 5"/>
      <Unknown index="564" dependencies="1 2 3 4 5"/>
      <Unknown index="565" dependencies="1 2 3 4 5"/>
      <Unknown index="566" dependencies="1 2 3 4 5"/>
      <Unknown index="567" dependencies="1 2 3 4 5"/>
      <Unknown index="568" dependencies="1 2 3 4 5"/>
      <Unknown index="569" dependencies="1 2 3 4 5"/>
      <Unknown index="570" dependencies="1 2 3 4 5"/>
      <Unknown index="571" dependencies="1 2 3 4 5"/>
      <Unknown index="572" dependencies="1 2 3 4 5"/>
      <Unknown index="573" dependencies="1 2 3 4 5"/>
      <Unknown index="574" dependencies="1 2 3 4 5"/>
      <Unknown index="575" dependencies="1 2 3 4 5"/>
      <Unknown index="576" dependencies="1 2 3 4 5"/>
      <Unknown index="577" dependencies="1 2 3 4 5"/>
      <Unknown index="578" dependencies="1 2 3 4 5"/>
      <Unknown index="579" dependencies="1 2 3 4 5"/>
      <Unknown index="580" dependencies="1 2 3 4 5"/>
      <Unknown index="581" dependencies="1 2 3 4 5"/>
      <Unknown index="582" dependencies="1 2 3 4 5"/>
      <Unknown index="583" dependencies="1 2 3 4 5"/>
      <Unknown index="584" dependencies="1 2 3 4 5"/>
      <Unknown index="585" dependencies="1 2 3 4 5"/>
      <Unknown index="586" dependencies="1 2 3 4 5"/>
      <Unknown index="587" dependencies="1 2 3 4 5"/>
      <Unknown index="588" dependencies="1 2 3 4 5"/>
      <Unknown index="589" dependencies="1 2 3 4 5"/>
      <Unknown index="590" dependencies="1 2 3 4 5"/>
      <Unknown index="591" dependencies="1 2 3 4 5"/>
      <Unknown index="592" dependencies="1 2 3 4 5"/>
      <Unknown index="593" dependencies="1 2 3 4 5"/>
      <Unknown index="594" dependencies="1 2 3 4 5"/>
      <Unknown index="595" dependencies="1 2 3 4 5"/>
      <Unknown index="596" dependencies="1 2 3 4 5"/>
      <Unknown index="597" dependencies="1 2 3 4 5"/>
      <Unknown index="598" dependencies="1 2 3 4 5"/>
      <Unknown index="599" dependencies="1 2 3 4 5"/>
      <Unknown index="600" dependencies="1 2 3 4 5"/>
      <Unknown index="601" dependencies="1 2 3 4 5"/>
      <Unknown index="602" dependencies="1 2 3 4 5"/>
      <Unknown index="603" dependencies="1 2 3 4 5"/>
      <Unknown index="604" dependencies="1 2 3 4 5"/>
      <Unknown index="605" dependencies="1 2 3 4 5"/>
      <Unknown index="606" dependencies="1 2 3 4 5"/>
      <Unknown index="607" dependencies="1 2 3 4 5"/>
      <Unknown index="608" dependencies="1 2 3 4 5"/>
      <Unknown index="609" dependencies="1 2 3 4 5"/>
      <Unknown index="610" dependencies="1 2 3 4 5"/>
      <Unknown index="611" dependencies="1 2 3 4 5"/>
      <Unknown index="612" dependencies="1 2 3 4 5"/>
      <Unknown index="613" dependencies="1 2 3 4 5"/>
      <Unknown index="614" dependencies="1 2 3 4 5"/>
      <Unknown index="615" dependencies="1 2 3 4 5"/>
      <Unknown index="616" dependencies="1 2 3 4 5"/>
      <Unknown index="617" dependencies="1 2 3 4 5"/>
      <Unknown index="618" dependencies="1 2 3 4 5"/>
      <Unknown index="619" dependencies="1 2 3 4 5"/>
      <Unknown index="620" dependencies="1 2 3 4 5"/>
      <Unknown index="621" dependencies="1 2 3 4 5"/>
      <Unknown index="622" dependencies="1 2 3 4 5"/>
      <Unknown index="623" dependencies="1 2 3 4 5"/>
      <Unknown index="624" dependencies="1 2 3 4 5"/>
      <Unknown index="625" dependencies="1 2 3 4 5"/>
      <Unknown index="626" dependencies="1 2 3 4 5"/>
      <Unknown index="627" dependencies="1 2 3 4 5"/>
      <Unknown index="628" dependencies="1 2 3 4 5"/>
      <Unknown index="629" dependencies="1 2 3 4 5"/>
      <Unknown index="630" dependencies="1 2 3 4 5"/>
      <Unknown index="631" dependencies="1 2 3 4 5"/>
      <Unknown index="632" dependencies="1 2 3 4 5"/>
      <Unknown index="633" dependencies="1 2 3 4 5"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="20" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="21" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="22" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="23" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="24" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="25" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="26" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="27" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="28" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="29" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="30" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="31" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="32" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="33" dependencies=""/>
      <Unknown index="34" dependencies="7 8"/>
      <Unknown index="35" dependencies="7 8"/>
      <Unknown index="36" dependencies="7 8"/>
      <Unknown index="37" dependencies="7 8"/>
      <Unknown index="38" dependencies="7 8"/>
      <Unknown index="39" dependencies="7 8"/>
      <Unknown index="40" dependencies="7 8"/>
      <Unknown index="41" dependencies="7 8"/>
      <Unknown index="42" dependencies="7 8"/>
      <Unknown index="43" dependencies="7 8"/>
      <Unknown index="44" dependencies="7 8"/>
      <Unknown index="45" dependencies="7 8"/>
      <Unknown index="46" dependencies="7 8"/>
      <Unknown index="47" dependencies="7 8"/>
      <Unknown index="48" dependencies="7 8"/>
      <Unknown index="49" dependencies="7 8"/>
      <Unknown index="50" dependencies="7 8"/>
      <Unknown index="51" dependencies="7 8"/>
      <Unknown index="52" dependencies="7 8"/>
      <Unknown index="53" dependencies="7 8"/>
      <Unknown index="54" dependencies="7 8"/>
      <Unknown index="55" dependencies="7 8"/>
      <Unknown index="56" dependencies="7 8"/>
      <Unknown index="57" dependencies="7 8"/>
      <Unknown index="58" dependencies="7 8"/>
      <Unknown index="59" dependencies="7 8"/>
      <Unknown index="60" dependencies="7 8"/>
      <Unknown index="61" dependencies="7 8"/>
      <Unknown index="62" dependencies="7 8"/>
      <Unknown index="63" dependencies="7 8"/>
      <Unknown index="64" dependencies="7 8"/>
      <Unknown index="65" dependencies="7 8"/>
      <Unknown index="66" dependencies="7 8"/>
      <Unknown index="67" dependencies="7 8"/>
      <Unknown index="68" dependencies="7 8"/>
      <Unknown index="69" dependencies="7 8"/>
      <Unknown index="70" dependencies="7 8"/>
      <Unknown index="71" dependencies="7 8"/>
      <Unknown index="72" dependencies="7 8"/>
      <Unknown index="73" dependencies="7 8"/>
      <Unknown index="74" dependencies="7 8"/>
      <Unknown index="75" dependencies="7 8"/>
      <Unknown index="76" dependencies="7 8"/>
      <Unknown index="77" dependencies="7 8"/>
      <Unknown index="78" dependencies="7 8"/>
      <Unknown index="79" dependencies="7 8"/>
      <Unknown index="80" dependencies="7 8"/>
      <Unknown index="81" dependencies="7 8"/>
      <Unknown index="82" dependencies="7 8"/>
      <Unknown index="83" dependencies="7 8"/>
      <Unknown index="84" dependencies="9"/>
      <Unknown index="85" dependencies="9"/>
      <Unknown index="86" dependencies="9"/>
      <Unknown index="87" dependencies="9"/>
      <Unknown index="88" dependencies="9"/>
      <Unknown index="89" dependencies="9"/>
      <Unknown index="90" dependencies="9"/>
      <Unknown index="91" dependencies="9"/>
      <Unknown index="92" dependencies="9"/>
      <Unknown index="93" dependencies="9"/>
      <Unknown index="94" dependencies="9"/>
      <Unknown index="95" dependencies="9"/>
      <Unknown index="96" dependencies="9"/>
      <Unknown index="97" dependencies="9"/>
      <Unknown index="98" dependencies="9"/>
      <Unknown index="99" dependencies="9"/>
      <Unknown index="100" dependencies="9"/>
      <Unknown index="101" dependencies="9"/>
      <Unknown index="102" dependencies="9"/>
      <Unknown index="103" dependencies="9"/>
      <Unknown index="104" dependencies="9"/>
      <Unknown index="105" dependencies="9"/>
      <Unknown index="106" dependencies="9"/>
      <Unknown index="107" dependencies="9"/>
      <Unknown index="108" dependencies="9"/>
      <Unknown index="109" dependencies="9"/>
      <Unknown index="110" dependencies="9"/>
      <Unknown index="111" dependencies="9"/>
      <Unknown index="112" dependencies="9"/>
      <Unknown index="113" dependencies="9"/>
      <Unknown index="114" dependencies="9"/>
      <Unknown index="115" dependencies="9"/>
      <Unknown index="116" dependencies="9"/>
      <Unknown index="117" dependencies="9"/>
      <Unknown index="118" dependencies="9"/>
      <Unknown index="119" dependencies="9"/>
      <Unknown index="120" dependencies="9"/>
      <Unknown index="121" dependencies="9"/>
      <Unknown index="122" dependencies="9"/>
      <Unknown index="123" dependencies="9"/>
      <Unknown index="124" dependencies="9"/>
      <Unknown index="125" dependencies="9"/>
      <Unknown index="126" dependencies="9"/>
      <Unknown index="127" dependencies="9"/>
      <Unknown index="128" dependencies="9"/>
      <Unknown index="129" dependencies="9"/>
      <Unknown index="130" dependencies="9"/>
      <Unknown index="131" dependencies="9"/>
      <Unknown index="132" dependencies="9"/>
      <Unknown index="133" dependencies="9"/>
      <Unknown index="134" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="135" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="136" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="137" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="138" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="139" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="140" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="141" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="142" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="143" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="144" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="145" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="146" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="147" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="148" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="149" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="150" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="151" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="152" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="153" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="154" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="155" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="156" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="157" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="158" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="159" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="160" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="161" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="162" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="163" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="164" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="165" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="166" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="167" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="168" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="169" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="170" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="171" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="172" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="173" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="174" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="175" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="176" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="177" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="178" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="179" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="180" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="181" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="182" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="183" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="184" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="185" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="186" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="187" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="188" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="189" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="190" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="191" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="192" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="193" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="194" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="195" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="196" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="197" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="198" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="199" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="200" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="201" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="202" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="203" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="204" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="205" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="206" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="207" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="208" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="209" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="210" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="211" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="212" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="213" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="214" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="215" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="216" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="217" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="218" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="219" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="220" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="221" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="222" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="223" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="224" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="225" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="226" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="227" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="228" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="229" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="230" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="231" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="232" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="233" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="234" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="235" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="236" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="237" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="238" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="239" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="240" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="241" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="242" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="243" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="244" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="245" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="246" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="247" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="248" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="249" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="250" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="251" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="252" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="253" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="254" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="255" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="256" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="257" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="258" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="259" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="260" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="261" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="262" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="263" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="264" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="265" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="266" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="267" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="268" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="269" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="270" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="271" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="272" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="273" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="274" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="275" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="276" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="277" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="278" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="279" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="280" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="281" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="282" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="283" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="284" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="285" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="286" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="287" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="288" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="289" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="290" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="291" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="292" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="293" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="294" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="295" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="296" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="297" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="298" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="299" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="300" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="301" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="302" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="303" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="304" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="305" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="306" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="307" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="308" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="309" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="310" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="311" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="312" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="313" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="314" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="315" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="316" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="317" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="318" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="319" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="320" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="321" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="322" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="323" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="324" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="325" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="326" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="327" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="328" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="329" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="330" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="331" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="332" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="333" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="334" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="335" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="336" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="337" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="338" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="339" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="340" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="341" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="342" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="343" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="344" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="345" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="346" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="347" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="348" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="349" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="350" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="351" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="352" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="353" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="354" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="355" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="356" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="357" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="358" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="359" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="360" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="361" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="362" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="363" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="364" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="365" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="366" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="367" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="368" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="369" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="370" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="371" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="372" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="373" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="374" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="375" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="376" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="377" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="378" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="379" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="380" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="381" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="382" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="383" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="384" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="385" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="386" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="387" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="388" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="389" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="390" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="391" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="392" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="393" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="394" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="395" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="396" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="397" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="398" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="399" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="400" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="401" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="402" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="403" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="404" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="405" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="406" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="407" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="408" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="409" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="410" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="411" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="412" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="413" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="414" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="415" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="416" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="417" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="418" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="419" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="420" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="421" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="422" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="423" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="424" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="425" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="426" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="427" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="428" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="429" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="430" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="431" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="432" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="433" dependencies="6 7 8 9 10 11 12"/>
      <Unknown index="434" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="435" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="436" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="437" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="438" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="439" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="440" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="441" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="442" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="443" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="444" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="445" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="446" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="447" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="448" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="449" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="450" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="451" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="452" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="453" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="454" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="455" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="456" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="457" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="458" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="459" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="460" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="461" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="462" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="463" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="464" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="465" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="466" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="467" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="468" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="469" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="470" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="471" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="472" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="473" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="474" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="475" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="476" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="477" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="478" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="479" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="480" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="481" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="482" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="483" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="484" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="485" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="486" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="487" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="488" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="489" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="490" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="491" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="492" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="493" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="494" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="495" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="496" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="497" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="498" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="499" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="500" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="501" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="502" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="503" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="504" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="505" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="506" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="507" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="508" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="509" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="510" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="511" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="512" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="513" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="514" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="515" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="516" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="517" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="518" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="519" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="520" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="521" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="522" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="523" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="524" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="525" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="526" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="527" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="528" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="529" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="530" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="531" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="532" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="533" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="534" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="535" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="536" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="537" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="538" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="539" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="540" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="541" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="542" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="543" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="544" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="545" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="546" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="547" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="548" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="549" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="550" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="551" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="552" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="553" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="554" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="555" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="556" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="557" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="558" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="559" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="560" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="561" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="562" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="563" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="564" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="565" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="566" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="567" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="568" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="569" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="570" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="571" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="572" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="573" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="574" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="575" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="576" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="577" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="578" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="579" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="580" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="581" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="582" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="583" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="584" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="585" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="586" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="587" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="588" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="589" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="590" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="591" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="592" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="593" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="594" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="595" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="596" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="597" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="598" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="599" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="600" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="601" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="602" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="603" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="604" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="605" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="606" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="607" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="608" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="609" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="610" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="611" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="612" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="613" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="614" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="615" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="616" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="617" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="618" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="619" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="620" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="621" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="622" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="623" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="624" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="625" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="626" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="627" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="628" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="629" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="630" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="631" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="632" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
      <Unknown index="633" dependencies="1 2 3 4 5 6 7 8 9 10 11 12"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
