<?xml version="1.0" encoding="UTF-8"?>
<!-- Generated from the variables table src/fmus/coach.rs by fmu-build; do not edit. -->
<fmiModelDescription
  fmiVersion="2.0"
  modelName="Coach"
  guid="{48c3c12b-381a-3308-88f0-f33edde66ec0}"
  description="Whole coach over both rails: car body and two bogie frames (bounce, pitch and roll) on the secondary suspension at each bogie side, driven by the eight primary suspension forces of four wheelsets (co-simulation partner of WheelsetTrack)"
  version="0.1.0"
  license="MIT OR Apache-2.0"
  generationTool="wheelrail fmu-build 0.1.0"
  variableNamingConvention="structured">
  <CoSimulation modelIdentifier="Coach" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="true" maxOutputDerivativeOrder="1" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="kg"><BaseUnit kg="1"/></Unit>
    <Unit name="kg.m2"><BaseUnit kg="1" m="2"/></Unit>
    <Unit name="m"><BaseUnit m="1"/></Unit>
    <Unit name="s"><BaseUnit s="1"/></Unit>
    <Unit name="m/s"><BaseUnit m="1" s="-1"/></Unit>
    <Unit name="m/s2"><BaseUnit m="1" s="-2"/></Unit>
    <Unit name="N"><BaseUnit kg="1" m="1" s="-2"/></Unit>
    <Unit name="N/m"><BaseUnit kg="1" s="-2"/></Unit>
    <Unit name="N.s/m"><BaseUnit kg="1" s="-1"/></Unit>
    <Unit name="rad"><BaseUnit/></Unit>
    <Unit name="rad/s2"><BaseUnit s="-2"/></Unit>
    <Unit name="1"><BaseUnit/></Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logStatusError" description="Calls that return fmi2Error or fmi2Fatal, with the reason (always logged)"/>
    <Category name="logStatusWarning" description="Calls that return fmi2Warning"/>
    <Category name="logCalls" description="Every fmi2 call, with its arguments"/>
    <Category name="logEvents" description="State-machine transitions"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="0.02" stepSize="0.0001"/>
  <ModelVariables>
    <!-- 1 -->
    <ScalarVariable name="vehicle.carBodyMass" valueReference="61" description="Car body mass m_c, the whole car body [kg]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0" start="41762"/>
    </ScalarVariable>
    <!-- 2 -->
    <ScalarVariable name="vehicle.carBodyPitchInertia" valueReference="62" description="Car body pitch moment of inertia about its centre J_c [kg.m2]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" start="2000000"/>
    </ScalarVariable>
    <!-- 3 -->
    <ScalarVariable name="vehicle.carBodyRollInertia" valueReference="72" description="Car body roll moment of inertia about its centre I_c [kg.m2] (SPEC 9: the Manchester benchmark&apos;s, scaled by mass)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" start="74130"/>
    </ScalarVariable>
    <!-- 4 -->
    <ScalarVariable name="vehicle.bogieMass" valueReference="63" description="Bogie frame mass m_b, each bogie [kg]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0" start="2800"/>
    </ScalarVariable>
    <!-- 5 -->
    <ScalarVariable name="vehicle.bogiePitchInertia" valueReference="64" description="Bogie frame pitch moment of inertia about its centre J_b, each bogie [kg.m2]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" start="2800"/>
    </ScalarVariable>
    <!-- 6 -->
    <ScalarVariable name="vehicle.bogieRollInertia" valueReference="73" description="Bogie frame roll moment of inertia about its centre I_b, each bogie [kg.m2]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" start="1844"/>
    </ScalarVariable>
    <!-- 7 -->
    <ScalarVariable name="vehicle.secondaryStiffness" valueReference="65" description="Secondary suspension stiffness k_s at each side of each bogie, between the bogie frame and the car body [N/m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="0" start="410000"/>
    </ScalarVariable>
    <!-- 8 -->
    <ScalarVariable name="vehicle.secondaryDamping" valueReference="66" description="Secondary suspension damping c_s at each side of each bogie [N.s/m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0" start="26000"/>
    </ScalarVariable>
    <!-- 9 -->
    <ScalarVariable name="vehicle.secondaryLateralSemiSpacing" valueReference="74" description="Lateral semi-spacing s of the secondary suspensions, at +s (left) and -s (right) of the centre line [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" start="1"/>
    </ScalarVariable>
    <!-- 10 -->
    <ScalarVariable name="vehicle.bogieSpacing" valueReference="67" description="Distance L between the bogie centres [m]; the wheelsets sit 0, b, L, L + b behind wheelset 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" start="19"/>
    </ScalarVariable>
    <!-- 11 -->
    <ScalarVariable name="vehicle.wheelbase" valueReference="68" description="Bogie wheelbase b, distance between a bogie&apos;s two wheelsets [m]; less than vehicle.bogieSpacing" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" start="2.5"/>
    </ScalarVariable>
    <!-- 12 -->
    <ScalarVariable name="vehicle.gravity" valueReference="69" description="Gravitational acceleration g [m/s2]: the static wheel loads are g (wheelset.mass/2 + m_b/4 + m_c/8) for the symmetric coach" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" min="0" start="9.81"/>
    </ScalarVariable>
    <!-- 13 -->
    <ScalarVariable name="suspension.lateralSemiSpacing" valueReference="86" description="Lateral semi-spacing a of the primary suspensions, the bogie points at +a (left) and -a (right) [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" start="1"/>
    </ScalarVariable>
    <!-- 14 -->
    <ScalarVariable name="wheelset.mass" valueReference="84" description="Wheelset mass, both wheels [kg]; it enters the static loads only (each wheel&apos;s own weight wheelset.mass g / 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0" start="622"/>
    </ScalarVariable>
    <!-- 15 -->
    <ScalarVariable name="solver.timeStep" valueReference="22" description="Largest internal Newmark time step of the bodies dt [s]; a communication step is split into equal steps no longer" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="1e-8" max="0.01" start="1e-4"/>
    </ScalarVariable>
    <!-- 16 -->
    <ScalarVariable name="solver.newmarkGamma" valueReference="23" description="Newmark gamma [1] (1/2: no numerical damping)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.5" max="1" start="0.5"/>
    </ScalarVariable>
    <!-- 17 -->
    <ScalarVariable name="solver.newmarkBeta" valueReference="24" description="Newmark beta [1] (1/4 with gamma 1/2: average acceleration)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.25" max="0.5" start="0.25"/>
    </ScalarVariable>
    <!-- 18 -->
    <ScalarVariable name="wheelset[1].left.couplingStiffness" valueReference="1070" description="Interface Jacobian dP/dz_b of wheelset 1&apos;s left wheel&apos;s suspension force [N/m]: inside a communication step the bogie frame feels P = P_n + couplingStiffness (z_b - z_b,prev) + couplingDamping (v_b - v_b,prev), integrated implicitly, anchored at the bogie motion of the previous communication point (which a Jacobi master&apos;s P_n was computed from); 0: plain Jacobi, the force held; the track FMU&apos;s primary stiffness k_r, from its directional derivative" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="0" start="0"/>
    </ScalarVariable>
    <!-- 19 -->
    <ScalarVariable name="wheelset[1].left.couplingDamping" valueReference="1071" description="Interface Jacobian dP/dv_b of wheelset 1&apos;s left wheel&apos;s suspension force [N.s/m] (see couplingStiffness; the track FMU&apos;s primary damping c_r)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0" start="0"/>
    </ScalarVariable>
    <!-- 20 -->
    <ScalarVariable name="wheelset[1].right.couplingStiffness" valueReference="2070" description="Interface Jacobian dP/dz_b of wheelset 1&apos;s right wheel&apos;s suspension force [N/m]: inside a communication step the bogie frame feels P = P_n + couplingStiffness (z_b - z_b,prev) + couplingDamping (v_b - v_b,prev), integrated implicitly, anchored at the bogie motion of the previous communication point (which a Jacobi master&apos;s P_n was computed from); 0: plain Jacobi, the force held; the track FMU&apos;s primary stiffness k_r, from its directional derivative" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="0" start="0"/>
    </ScalarVariable>
    <!-- 21 -->
    <ScalarVariable name="wheelset[1].right.couplingDamping" valueReference="2071" description="Interface Jacobian dP/dv_b of wheelset 1&apos;s right wheel&apos;s suspension force [N.s/m] (see couplingStiffness; the track FMU&apos;s primary damping c_r)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0" start="0"/>
    </ScalarVariable>
    <!-- 22 -->
    <ScalarVariable name="wheelset[2].left.couplingStiffness" valueReference="3070" description="Interface Jacobian dP/dz_b of wheelset 2&apos;s left wheel&apos;s suspension force [N/m]: inside a communication step the bogie frame feels P = P_n + couplingStiffness (z_b - z_b,prev) + couplingDamping (v_b - v_b,prev), integrated implicitly, anchored at the bogie motion of the previous communication point (which a Jacobi master&apos;s P_n was computed from); 0: plain Jacobi, the force held; the track FMU&apos;s primary stiffness k_r, from its directional derivative" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="0" start="0"/>
    </ScalarVariable>
    <!-- 23 -->
    <ScalarVariable name="wheelset[2].left.couplingDamping" valueReference="3071" description="Interface Jacobian dP/dv_b of wheelset 2&apos;s left wheel&apos;s suspension force [N.s/m] (see couplingStiffness; the track FMU&apos;s primary damping c_r)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0" start="0"/>
    </ScalarVariable>
    <!-- 24 -->
    <ScalarVariable name="wheelset[2].right.couplingStiffness" valueReference="4070" description="Interface Jacobian dP/dz_b of wheelset 2&apos;s right wheel&apos;s suspension force [N/m]: inside a communication step the bogie frame feels P = P_n + couplingStiffness (z_b - z_b,prev) + couplingDamping (v_b - v_b,prev), integrated implicitly, anchored at the bogie motion of the previous communication point (which a Jacobi master&apos;s P_n was computed from); 0: plain Jacobi, the force held; the track FMU&apos;s primary stiffness k_r, from its directional derivative" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="0" start="0"/>
    </ScalarVariable>
    <!-- 25 -->
    <ScalarVariable name="wheelset[2].right.couplingDamping" valueReference="4071" description="Interface Jacobian dP/dv_b of wheelset 2&apos;s right wheel&apos;s suspension force [N.s/m] (see couplingStiffness; the track FMU&apos;s primary damping c_r)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0" start="0"/>
    </ScalarVariable>
    <!-- 26 -->
    <ScalarVariable name="wheelset[3].left.couplingStiffness" valueReference="5070" description="Interface Jacobian dP/dz_b of wheelset 3&apos;s left wheel&apos;s suspension force [N/m]: inside a communication step the bogie frame feels P = P_n + couplingStiffness (z_b - z_b,prev) + couplingDamping (v_b - v_b,prev), integrated implicitly, anchored at the bogie motion of the previous communication point (which a Jacobi master&apos;s P_n was computed from); 0: plain Jacobi, the force held; the track FMU&apos;s primary stiffness k_r, from its directional derivative" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="0" start="0"/>
    </ScalarVariable>
    <!-- 27 -->
    <ScalarVariable name="wheelset[3].left.couplingDamping" valueReference="5071" description="Interface Jacobian dP/dv_b of wheelset 3&apos;s left wheel&apos;s suspension force [N.s/m] (see couplingStiffness; the track FMU&apos;s primary damping c_r)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0" start="0"/>
    </ScalarVariable>
    <!-- 28 -->
    <ScalarVariable name="wheelset[3].right.couplingStiffness" valueReference="6070" description="Interface Jacobian dP/dz_b of wheelset 3&apos;s right wheel&apos;s suspension force [N/m]: inside a communication step the bogie frame feels P = P_n + couplingStiffness (z_b - z_b,prev) + couplingDamping (v_b - v_b,prev), integrated implicitly, anchored at the bogie motion of the previous communication point (which a Jacobi master&apos;s P_n was computed from); 0: plain Jacobi, the force held; the track FMU&apos;s primary stiffness k_r, from its directional derivative" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="0" start="0"/>
    </ScalarVariable>
    <!-- 29 -->
    <ScalarVariable name="wheelset[3].right.couplingDamping" valueReference="6071" description="Interface Jacobian dP/dv_b of wheelset 3&apos;s right wheel&apos;s suspension force [N.s/m] (see couplingStiffness; the track FMU&apos;s primary damping c_r)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0" start="0"/>
    </ScalarVariable>
    <!-- 30 -->
    <ScalarVariable name="wheelset[4].left.couplingStiffness" valueReference="7070" description="Interface Jacobian dP/dz_b of wheelset 4&apos;s left wheel&apos;s suspension force [N/m]: inside a communication step the bogie frame feels P = P_n + couplingStiffness (z_b - z_b,prev) + couplingDamping (v_b - v_b,prev), integrated implicitly, anchored at the bogie motion of the previous communication point (which a Jacobi master&apos;s P_n was computed from); 0: plain Jacobi, the force held; the track FMU&apos;s primary stiffness k_r, from its directional derivative" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="0" start="0"/>
    </ScalarVariable>
    <!-- 31 -->
    <ScalarVariable name="wheelset[4].left.couplingDamping" valueReference="7071" description="Interface Jacobian dP/dv_b of wheelset 4&apos;s left wheel&apos;s suspension force [N.s/m] (see couplingStiffness; the track FMU&apos;s primary damping c_r)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0" start="0"/>
    </ScalarVariable>
    <!-- 32 -->
    <ScalarVariable name="wheelset[4].right.couplingStiffness" valueReference="8070" description="Interface Jacobian dP/dz_b of wheelset 4&apos;s right wheel&apos;s suspension force [N/m]: inside a communication step the bogie frame feels P = P_n + couplingStiffness (z_b - z_b,prev) + couplingDamping (v_b - v_b,prev), integrated implicitly, anchored at the bogie motion of the previous communication point (which a Jacobi master&apos;s P_n was computed from); 0: plain Jacobi, the force held; the track FMU&apos;s primary stiffness k_r, from its directional derivative" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="0" start="0"/>
    </ScalarVariable>
    <!-- 33 -->
    <ScalarVariable name="wheelset[4].right.couplingDamping" valueReference="8071" description="Interface Jacobian dP/dv_b of wheelset 4&apos;s right wheel&apos;s suspension force [N.s/m] (see couplingStiffness; the track FMU&apos;s primary damping c_r)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0" start="0"/>
    </ScalarVariable>
    <!-- 34 -->
    <ScalarVariable name="wheelset[1].left.suspensionForce" valueReference="1205" description="Total force P of static load and primary suspension on wheelset 1&apos;s left wheel, downward positive [N], the wheel model&apos;s wheelset[1].left.suspensionForce (= wheelset[1].left.staticLoad at rest; the bogie frame feels staticLoad - P)" causality="input" variability="continuous">
      <Real unit="N" min="-1e8" max="1e8" start="61128.56250000001"/>
    </ScalarVariable>
    <!-- 35 -->
    <ScalarVariable name="wheelset[1].right.suspensionForce" valueReference="2205" description="Total force P of static load and primary suspension on wheelset 1&apos;s right wheel, downward positive [N], the wheel model&apos;s wheelset[1].right.suspensionForce (= wheelset[1].right.staticLoad at rest; the bogie frame feels staticLoad - P)" causality="input" variability="continuous">
      <Real unit="N" min="-1e8" max="1e8" start="61128.56250000001"/>
    </ScalarVariable>
    <!-- 36 -->
    <ScalarVariable name="wheelset[2].left.suspensionForce" valueReference="3205" description="Total force P of static load and primary suspension on wheelset 2&apos;s left wheel, downward positive [N], the wheel model&apos;s wheelset[2].left.suspensionForce (= wheelset[2].left.staticLoad at rest; the bogie frame feels staticLoad - P)" causality="input" variability="continuous">
      <Real unit="N" min="-1e8" max="1e8" start="61128.56250000001"/>
    </ScalarVariable>
    <!-- 37 -->
    <ScalarVariable name="wheelset[2].right.suspensionForce" valueReference="4205" description="Total force P of static load and primary suspension on wheelset 2&apos;s right wheel, downward positive [N], the wheel model&apos;s wheelset[2].right.suspensionForce (= wheelset[2].right.staticLoad at rest; the bogie frame feels staticLoad - P)" causality="input" variability="continuous">
      <Real unit="N" min="-1e8" max="1e8" start="61128.56250000001"/>
    </ScalarVariable>
    <!-- 38 -->
    <ScalarVariable name="wheelset[3].left.suspensionForce" valueReference="5205" description="Total force P of static load and primary suspension on wheelset 3&apos;s left wheel, downward positive [N], the wheel model&apos;s wheelset[3].left.suspensionForce (= wheelset[3].left.staticLoad at rest; the bogie frame feels staticLoad - P)" causality="input" variability="continuous">
      <Real unit="N" min="-1e8" max="1e8" start="61128.56250000001"/>
    </ScalarVariable>
    <!-- 39 -->
    <ScalarVariable name="wheelset[3].right.suspensionForce" valueReference="6205" description="Total force P of static load and primary suspension on wheelset 3&apos;s right wheel, downward positive [N], the wheel model&apos;s wheelset[3].right.suspensionForce (= wheelset[3].right.staticLoad at rest; the bogie frame feels staticLoad - P)" causality="input" variability="continuous">
      <Real unit="N" min="-1e8" max="1e8" start="61128.56250000001"/>
    </ScalarVariable>
    <!-- 40 -->
    <ScalarVariable name="wheelset[4].left.suspensionForce" valueReference="7205" description="Total force P of static load and primary suspension on wheelset 4&apos;s left wheel, downward positive [N], the wheel model&apos;s wheelset[4].left.suspensionForce (= wheelset[4].left.staticLoad at rest; the bogie frame feels staticLoad - P)" causality="input" variability="continuous">
      <Real unit="N" min="-1e8" max="1e8" start="61128.56250000001"/>
    </ScalarVariable>
    <!-- 41 -->
    <ScalarVariable name="wheelset[4].right.suspensionForce" valueReference="8205" description="Total force P of static load and primary suspension on wheelset 4&apos;s right wheel, downward positive [N], the wheel model&apos;s wheelset[4].right.suspensionForce (= wheelset[4].right.staticLoad at rest; the bogie frame feels staticLoad - P)" causality="input" variability="continuous">
      <Real unit="N" min="-1e8" max="1e8" start="61128.56250000001"/>
    </ScalarVariable>
    <!-- 42 -->
    <ScalarVariable name="wheelset[1].left.staticLoad" valueReference="1101" description="Static load Q of wheelset 1&apos;s left wheel on the rail, its share of the coach plus its own weight wheelset.mass g / 2 [N] (constant)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 43 -->
    <ScalarVariable name="wheelset[1].left.bogieDisplacement" valueReference="1102" description="Displacement of the bogie point above wheelset 1&apos;s left wheel from static equilibrium, downward positive [m]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 44 -->
    <ScalarVariable name="wheelset[1].left.bogieVelocity" valueReference="1103" description="Velocity of the bogie point above wheelset 1&apos;s left wheel, downward positive [m/s]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 45 -->
    <ScalarVariable name="wheelset[1].right.staticLoad" valueReference="2101" description="Static load Q of wheelset 1&apos;s right wheel on the rail, its share of the coach plus its own weight wheelset.mass g / 2 [N] (constant)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 46 -->
    <ScalarVariable name="wheelset[1].right.bogieDisplacement" valueReference="2102" description="Displacement of the bogie point above wheelset 1&apos;s right wheel from static equilibrium, downward positive [m]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 47 -->
    <ScalarVariable name="wheelset[1].right.bogieVelocity" valueReference="2103" description="Velocity of the bogie point above wheelset 1&apos;s right wheel, downward positive [m/s]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 48 -->
    <ScalarVariable name="wheelset[2].left.staticLoad" valueReference="3101" description="Static load Q of wheelset 2&apos;s left wheel on the rail, its share of the coach plus its own weight wheelset.mass g / 2 [N] (constant)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 49 -->
    <ScalarVariable name="wheelset[2].left.bogieDisplacement" valueReference="3102" description="Displacement of the bogie point above wheelset 2&apos;s left wheel from static equilibrium, downward positive [m]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 50 -->
    <ScalarVariable name="wheelset[2].left.bogieVelocity" valueReference="3103" description="Velocity of the bogie point above wheelset 2&apos;s left wheel, downward positive [m/s]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 51 -->
    <ScalarVariable name="wheelset[2].right.staticLoad" valueReference="4101" description="Static load Q of wheelset 2&apos;s right wheel on the rail, its share of the coach plus its own weight wheelset.mass g / 2 [N] (constant)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 52 -->
    <ScalarVariable name="wheelset[2].right.bogieDisplacement" valueReference="4102" description="Displacement of the bogie point above wheelset 2&apos;s right wheel from static equilibrium, downward positive [m]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 53 -->
    <ScalarVariable name="wheelset[2].right.bogieVelocity" valueReference="4103" description="Velocity of the bogie point above wheelset 2&apos;s right wheel, downward positive [m/s]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 54 -->
    <ScalarVariable name="wheelset[3].left.staticLoad" valueReference="5101" description="Static load Q of wheelset 3&apos;s left wheel on the rail, its share of the coach plus its own weight wheelset.mass g / 2 [N] (constant)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 55 -->
    <ScalarVariable name="wheelset[3].left.bogieDisplacement" valueReference="5102" description="Displacement of the bogie point above wheelset 3&apos;s left wheel from static equilibrium, downward positive [m]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 56 -->
    <ScalarVariable name="wheelset[3].left.bogieVelocity" valueReference="5103" description="Velocity of the bogie point above wheelset 3&apos;s left wheel, downward positive [m/s]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 57 -->
    <ScalarVariable name="wheelset[3].right.staticLoad" valueReference="6101" description="Static load Q of wheelset 3&apos;s right wheel on the rail, its share of the coach plus its own weight wheelset.mass g / 2 [N] (constant)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 58 -->
    <ScalarVariable name="wheelset[3].right.bogieDisplacement" valueReference="6102" description="Displacement of the bogie point above wheelset 3&apos;s right wheel from static equilibrium, downward positive [m]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 59 -->
    <ScalarVariable name="wheelset[3].right.bogieVelocity" valueReference="6103" description="Velocity of the bogie point above wheelset 3&apos;s right wheel, downward positive [m/s]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 60 -->
    <ScalarVariable name="wheelset[4].left.staticLoad" valueReference="7101" description="Static load Q of wheelset 4&apos;s left wheel on the rail, its share of the coach plus its own weight wheelset.mass g / 2 [N] (constant)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 61 -->
    <ScalarVariable name="wheelset[4].left.bogieDisplacement" valueReference="7102" description="Displacement of the bogie point above wheelset 4&apos;s left wheel from static equilibrium, downward positive [m]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 62 -->
    <ScalarVariable name="wheelset[4].left.bogieVelocity" valueReference="7103" description="Velocity of the bogie point above wheelset 4&apos;s left wheel, downward positive [m/s]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 63 -->
    <ScalarVariable name="wheelset[4].right.staticLoad" valueReference="8101" description="Static load Q of wheelset 4&apos;s right wheel on the rail, its share of the coach plus its own weight wheelset.mass g / 2 [N] (constant)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 64 -->
    <ScalarVariable name="wheelset[4].right.bogieDisplacement" valueReference="8102" description="Displacement of the bogie point above wheelset 4&apos;s right wheel from static equilibrium, downward positive [m]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 65 -->
    <ScalarVariable name="wheelset[4].right.bogieVelocity" valueReference="8103" description="Velocity of the bogie point above wheelset 4&apos;s right wheel, downward positive [m/s]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 66 -->
    <ScalarVariable name="carBody.displacement" valueReference="220" description="Car body centre displacement from static equilibrium, downward positive [m]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 67 -->
    <ScalarVariable name="carBody.acceleration" valueReference="221" description="Car body centre vertical acceleration, downward positive [m/s2]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- 68 -->
    <ScalarVariable name="carBody.pitch" valueReference="222" description="Car body pitch from static equilibrium, positive when the rear goes down [rad]" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 69 -->
    <ScalarVariable name="carBody.roll" valueReference="223" description="Car body roll from static equilibrium, positive when the left side goes down [rad]" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 70 -->
    <ScalarVariable name="carBody.pitchAcceleration" valueReference="224" description="Car body pitch acceleration [rad/s2]" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <!-- 71 -->
    <ScalarVariable name="carBody.rollAcceleration" valueReference="225" description="Car body roll acceleration [rad/s2]" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <!-- 72 -->
    <ScalarVariable name="bogie[1].displacement" valueReference="230" description="Bounce of bogie 1&apos;s frame centre (wheelsets 1 and 2) from static equilibrium, downward positive [m]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 73 -->
    <ScalarVariable name="bogie[1].pitch" valueReference="231" description="Pitch of bogie 1&apos;s frame, positive when the rear goes down [rad]" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 74 -->
    <ScalarVariable name="bogie[1].roll" valueReference="234" description="Roll of bogie 1&apos;s frame, positive when the left side goes down [rad]" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 75 -->
    <ScalarVariable name="bogie[2].displacement" valueReference="232" description="Bounce of bogie 2&apos;s frame centre (wheelsets 3 and 4) from static equilibrium, downward positive [m]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 76 -->
    <ScalarVariable name="bogie[2].pitch" valueReference="233" description="Pitch of bogie 2&apos;s frame, positive when the rear goes down [rad]" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 77 -->
    <ScalarVariable name="bogie[2].roll" valueReference="235" description="Roll of bogie 2&apos;s frame, positive when the left side goes down [rad]" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="42" dependencies=""/>
      <Unknown index="43" dependencies=""/>
      <Unknown index="44" dependencies=""/>
      <Unknown index="45" dependencies=""/>
      <Unknown index="46" dependencies=""/>
      <Unknown index="47" dependencies=""/>
      <Unknown index="48" dependencies=""/>
      <Unknown index="49" dependencies=""/>
      <Unknown index="50" dependencies=""/>
      <Unknown index="51" dependencies=""/>
      <Unknown index="52" dependencies=""/>
      <Unknown index="53" dependencies=""/>
      <Unknown index="54" dependencies=""/>
      <Unknown index="55" dependencies=""/>
      <Unknown index="56" dependencies=""/>
      <Unknown index="57" dependencies=""/>
      <Unknown index="58" dependencies=""/>
      <Unknown index="59" dependencies=""/>
      <Unknown index="60" dependencies=""/>
      <Unknown index="61" dependencies=""/>
      <Unknown index="62" dependencies=""/>
      <Unknown index="63" dependencies=""/>
      <Unknown index="64" dependencies=""/>
      <Unknown index="65" dependencies=""/>
      <Unknown index="66" dependencies=""/>
      <Unknown index="67" dependencies=""/>
      <Unknown index="68" dependencies=""/>
      <Unknown index="69" dependencies=""/>
      <Unknown index="70" dependencies=""/>
      <Unknown index="71" dependencies=""/>
      <Unknown index="72" dependencies=""/>
      <Unknown index="73" dependencies=""/>
      <Unknown index="74" dependencies=""/>
      <Unknown index="75" dependencies=""/>
      <Unknown index="76" dependencies=""/>
      <Unknown index="77" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="42"/>
      <Unknown index="43"/>
      <Unknown index="44"/>
      <Unknown index="45"/>
      <Unknown index="46"/>
      <Unknown index="47"/>
      <Unknown index="48"/>
      <Unknown index="49"/>
      <Unknown index="50"/>
      <Unknown index="51"/>
      <Unknown index="52"/>
      <Unknown index="53"/>
      <Unknown index="54"/>
      <Unknown index="55"/>
      <Unknown index="56"/>
      <Unknown index="57"/>
      <Unknown index="58"/>
      <Unknown index="59"/>
      <Unknown index="60"/>
      <Unknown index="61"/>
      <Unknown index="62"/>
      <Unknown index="63"/>
      <Unknown index="64"/>
      <Unknown index="65"/>
      <Unknown index="66"/>
      <Unknown index="67"/>
      <Unknown index="68"/>
      <Unknown index="69"/>
      <Unknown index="70"/>
      <Unknown index="71"/>
      <Unknown index="72"/>
      <Unknown index="73"/>
      <Unknown index="74"/>
      <Unknown index="75"/>
      <Unknown index="76"/>
      <Unknown index="77"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
