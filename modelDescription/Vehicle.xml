<?xml version="1.0" encoding="UTF-8"?>
<!-- Generated from the variables table src/fmus/vehicle.rs by fmu-build; do not edit. -->
<fmiModelDescription
  fmiVersion="2.0"
  modelName="Vehicle"
  guid="{a190a409-95b9-ae54-90fe-62009f86e676}"
  description="Half coach over one rail, vertical plane: car body and two bogie frames (bounce and pitch) on the secondary suspension, driven by the four wheels&apos; primary suspension forces (co-simulation partner of WheelRail4)"
  version="0.1.0"
  license="MIT OR Apache-2.0"
  generationTool="wheelrail fmu-build 0.1.0"
  variableNamingConvention="structured">
  <CoSimulation modelIdentifier="Vehicle" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="true" maxOutputDerivativeOrder="1" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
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
    <ScalarVariable name="vehicle.carBodyMass" valueReference="61" description="Car body mass m_c, the half on this rail [kg]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0" start="20881"/>
    </ScalarVariable>
    <!-- 2 -->
    <ScalarVariable name="vehicle.carBodyPitchInertia" valueReference="62" description="Car body pitch moment of inertia about its centre J_c, the half on this rail [kg.m2]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" start="1000000"/>
    </ScalarVariable>
    <!-- 3 -->
    <ScalarVariable name="vehicle.bogieMass" valueReference="63" description="Bogie frame mass m_b, each bogie, the half on this rail [kg]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0" start="1400"/>
    </ScalarVariable>
    <!-- 4 -->
    <ScalarVariable name="vehicle.bogiePitchInertia" valueReference="64" description="Bogie frame pitch moment of inertia about its centre J_b, each bogie, the half on this rail [kg.m2]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" start="1400"/>
    </ScalarVariable>
    <!-- 5 -->
    <ScalarVariable name="vehicle.secondaryStiffness" valueReference="65" description="Secondary suspension stiffness k_s between each bogie centre and the car body, the half on this rail [N/m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="0" start="410000"/>
    </ScalarVariable>
    <!-- 6 -->
    <ScalarVariable name="vehicle.secondaryDamping" valueReference="66" description="Secondary suspension damping c_s, each bogie, the half on this rail [N.s/m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0" start="26000"/>
    </ScalarVariable>
    <!-- 7 -->
    <ScalarVariable name="vehicle.bogieSpacing" valueReference="67" description="Distance L between the bogie centres [m]; the wheels sit at offsets 0, b, L, L + b" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" start="19"/>
    </ScalarVariable>
    <!-- 8 -->
    <ScalarVariable name="vehicle.wheelbase" valueReference="68" description="Bogie wheelbase b, distance between a bogie&apos;s two wheels [m]; less than vehicle.bogieSpacing" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" start="2.5"/>
    </ScalarVariable>
    <!-- 9 -->
    <ScalarVariable name="vehicle.gravity" valueReference="69" description="Gravitational acceleration g [m/s2]: the static wheel loads are g (m_w + m_b/2 + m_c/4) for the symmetric coach" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" min="0" start="9.81"/>
    </ScalarVariable>
    <!-- 10 -->
    <ScalarVariable name="wheel.mass" valueReference="1" description="Wheel mass m_w [kg], each wheel; it enters the static loads wheel[i].staticLoad only" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0" start="311"/>
    </ScalarVariable>
    <!-- 11 -->
    <ScalarVariable name="solver.timeStep" valueReference="22" description="Largest internal Newmark time step of the bodies dt [s]; a communication step is split into equal steps no longer" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="1e-8" max="0.01" start="1e-4"/>
    </ScalarVariable>
    <!-- 12 -->
    <ScalarVariable name="solver.newmarkGamma" valueReference="23" description="Newmark gamma [1] (1/2: no numerical damping)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.5" max="1" start="0.5"/>
    </ScalarVariable>
    <!-- 13 -->
    <ScalarVariable name="solver.newmarkBeta" valueReference="24" description="Newmark beta [1] (1/4 with gamma 1/2: average acceleration)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.25" max="0.5" start="0.25"/>
    </ScalarVariable>
    <!-- 14 -->
    <ScalarVariable name="wheel[1].couplingStiffness" valueReference="1070" description="Interface Jacobian dP/dz_b of wheel 1&apos;s suspension force [N/m]: inside a communication step the bogie frame feels P = P_n + couplingStiffness (z_b - z_b,prev) + couplingDamping (v_b - v_b,prev), integrated implicitly, anchored at the bogie motion of the previous communication point (which a Jacobi master&apos;s P_n was computed from); 0: plain Jacobi, the force held; the track FMU&apos;s primary stiffness k_r, from its directional derivative" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="0" start="0"/>
    </ScalarVariable>
    <!-- 15 -->
    <ScalarVariable name="wheel[1].couplingDamping" valueReference="1071" description="Interface Jacobian dP/dv_b of wheel 1&apos;s suspension force [N.s/m] (see couplingStiffness; the track FMU&apos;s primary damping c_r)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0" start="0"/>
    </ScalarVariable>
    <!-- 16 -->
    <ScalarVariable name="wheel[2].couplingStiffness" valueReference="2070" description="Interface Jacobian dP/dz_b of wheel 2&apos;s suspension force [N/m]: inside a communication step the bogie frame feels P = P_n + couplingStiffness (z_b - z_b,prev) + couplingDamping (v_b - v_b,prev), integrated implicitly, anchored at the bogie motion of the previous communication point (which a Jacobi master&apos;s P_n was computed from); 0: plain Jacobi, the force held; the track FMU&apos;s primary stiffness k_r, from its directional derivative" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="0" start="0"/>
    </ScalarVariable>
    <!-- 17 -->
    <ScalarVariable name="wheel[2].couplingDamping" valueReference="2071" description="Interface Jacobian dP/dv_b of wheel 2&apos;s suspension force [N.s/m] (see couplingStiffness; the track FMU&apos;s primary damping c_r)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0" start="0"/>
    </ScalarVariable>
    <!-- 18 -->
    <ScalarVariable name="wheel[3].couplingStiffness" valueReference="3070" description="Interface Jacobian dP/dz_b of wheel 3&apos;s suspension force [N/m]: inside a communication step the bogie frame feels P = P_n + couplingStiffness (z_b - z_b,prev) + couplingDamping (v_b - v_b,prev), integrated implicitly, anchored at the bogie motion of the previous communication point (which a Jacobi master&apos;s P_n was computed from); 0: plain Jacobi, the force held; the track FMU&apos;s primary stiffness k_r, from its directional derivative" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="0" start="0"/>
    </ScalarVariable>
    <!-- 19 -->
    <ScalarVariable name="wheel[3].couplingDamping" valueReference="3071" description="Interface Jacobian dP/dv_b of wheel 3&apos;s suspension force [N.s/m] (see couplingStiffness; the track FMU&apos;s primary damping c_r)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0" start="0"/>
    </ScalarVariable>
    <!-- 20 -->
    <ScalarVariable name="wheel[4].couplingStiffness" valueReference="4070" description="Interface Jacobian dP/dz_b of wheel 4&apos;s suspension force [N/m]: inside a communication step the bogie frame feels P = P_n + couplingStiffness (z_b - z_b,prev) + couplingDamping (v_b - v_b,prev), integrated implicitly, anchored at the bogie motion of the previous communication point (which a Jacobi master&apos;s P_n was computed from); 0: plain Jacobi, the force held; the track FMU&apos;s primary stiffness k_r, from its directional derivative" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="0" start="0"/>
    </ScalarVariable>
    <!-- 21 -->
    <ScalarVariable name="wheel[4].couplingDamping" valueReference="4071" description="Interface Jacobian dP/dv_b of wheel 4&apos;s suspension force [N.s/m] (see couplingStiffness; the track FMU&apos;s primary damping c_r)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0" start="0"/>
    </ScalarVariable>
    <!-- 22 -->
    <ScalarVariable name="wheel[1].suspensionForce" valueReference="1205" description="Total force P of static load and primary suspension on wheel 1, downward positive [N], the wheel model&apos;s wheel[1].suspensionForce (= wheel[1].staticLoad at rest; the bogie frame feels staticLoad - P)" causality="input" variability="continuous">
      <Real unit="N" min="-1e8" max="1e8" start="61128.56250000001"/>
    </ScalarVariable>
    <!-- 23 -->
    <ScalarVariable name="wheel[2].suspensionForce" valueReference="2205" description="Total force P of static load and primary suspension on wheel 2, downward positive [N], the wheel model&apos;s wheel[2].suspensionForce (= wheel[2].staticLoad at rest; the bogie frame feels staticLoad - P)" causality="input" variability="continuous">
      <Real unit="N" min="-1e8" max="1e8" start="61128.56250000001"/>
    </ScalarVariable>
    <!-- 24 -->
    <ScalarVariable name="wheel[3].suspensionForce" valueReference="3205" description="Total force P of static load and primary suspension on wheel 3, downward positive [N], the wheel model&apos;s wheel[3].suspensionForce (= wheel[3].staticLoad at rest; the bogie frame feels staticLoad - P)" causality="input" variability="continuous">
      <Real unit="N" min="-1e8" max="1e8" start="61128.56250000001"/>
    </ScalarVariable>
    <!-- 25 -->
    <ScalarVariable name="wheel[4].suspensionForce" valueReference="4205" description="Total force P of static load and primary suspension on wheel 4, downward positive [N], the wheel model&apos;s wheel[4].suspensionForce (= wheel[4].staticLoad at rest; the bogie frame feels staticLoad - P)" causality="input" variability="continuous">
      <Real unit="N" min="-1e8" max="1e8" start="61128.56250000001"/>
    </ScalarVariable>
    <!-- 26 -->
    <ScalarVariable name="wheel[1].staticLoad" valueReference="1101" description="Static load Q of wheel 1 on the rail, its share of the coach plus its own weight wheel.mass g [N] (constant)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 27 -->
    <ScalarVariable name="wheel[1].bogieDisplacement" valueReference="1102" description="Displacement of the bogie point above wheel 1 from static equilibrium, downward positive [m]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 28 -->
    <ScalarVariable name="wheel[1].bogieVelocity" valueReference="1103" description="Velocity of the bogie point above wheel 1, downward positive [m/s]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 29 -->
    <ScalarVariable name="wheel[2].staticLoad" valueReference="2101" description="Static load Q of wheel 2 on the rail, its share of the coach plus its own weight wheel.mass g [N] (constant)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 30 -->
    <ScalarVariable name="wheel[2].bogieDisplacement" valueReference="2102" description="Displacement of the bogie point above wheel 2 from static equilibrium, downward positive [m]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 31 -->
    <ScalarVariable name="wheel[2].bogieVelocity" valueReference="2103" description="Velocity of the bogie point above wheel 2, downward positive [m/s]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 32 -->
    <ScalarVariable name="wheel[3].staticLoad" valueReference="3101" description="Static load Q of wheel 3 on the rail, its share of the coach plus its own weight wheel.mass g [N] (constant)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 33 -->
    <ScalarVariable name="wheel[3].bogieDisplacement" valueReference="3102" description="Displacement of the bogie point above wheel 3 from static equilibrium, downward positive [m]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 34 -->
    <ScalarVariable name="wheel[3].bogieVelocity" valueReference="3103" description="Velocity of the bogie point above wheel 3, downward positive [m/s]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 35 -->
    <ScalarVariable name="wheel[4].staticLoad" valueReference="4101" description="Static load Q of wheel 4 on the rail, its share of the coach plus its own weight wheel.mass g [N] (constant)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 36 -->
    <ScalarVariable name="wheel[4].bogieDisplacement" valueReference="4102" description="Displacement of the bogie point above wheel 4 from static equilibrium, downward positive [m]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 37 -->
    <ScalarVariable name="wheel[4].bogieVelocity" valueReference="4103" description="Velocity of the bogie point above wheel 4, downward positive [m/s]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 38 -->
    <ScalarVariable name="carBody.displacement" valueReference="220" description="Car body centre displacement from static equilibrium, downward positive [m]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 39 -->
    <ScalarVariable name="carBody.acceleration" valueReference="221" description="Car body centre vertical acceleration, downward positive [m/s2]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- 40 -->
    <ScalarVariable name="carBody.pitch" valueReference="222" description="Car body pitch from static equilibrium, positive when the rear goes down [rad]" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 41 -->
    <ScalarVariable name="bogie[1].displacement" valueReference="230" description="Bounce of bogie 1&apos;s frame centre (wheels 1 and 2) from static equilibrium, downward positive [m]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 42 -->
    <ScalarVariable name="bogie[1].pitch" valueReference="231" description="Pitch of bogie 1&apos;s frame, positive when the rear goes down [rad]" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 43 -->
    <ScalarVariable name="bogie[2].displacement" valueReference="232" description="Bounce of bogie 2&apos;s frame centre (wheels 3 and 4) from static equilibrium, downward positive [m]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 44 -->
    <ScalarVariable name="bogie[2].pitch" valueReference="233" description="Pitch of bogie 2&apos;s frame, positive when the rear goes down [rad]" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="26" dependencies=""/>
      <Unknown index="27" dependencies=""/>
      <Unknown index="28" dependencies=""/>
      <Unknown index="29" dependencies=""/>
      <Unknown index="30" dependencies=""/>
      <Unknown index="31" dependencies=""/>
      <Unknown index="32" dependencies=""/>
      <Unknown index="33" dependencies=""/>
      <Unknown index="34" dependencies=""/>
      <Unknown index="35" dependencies=""/>
      <Unknown index="36" dependencies=""/>
      <Unknown index="37" dependencies=""/>
      <Unknown index="38" dependencies=""/>
      <Unknown index="39" dependencies=""/>
      <Unknown index="40" dependencies=""/>
      <Unknown index="41" dependencies=""/>
      <Unknown index="42" dependencies=""/>
      <Unknown index="43" dependencies=""/>
      <Unknown index="44" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="26"/>
      <Unknown index="27"/>
      <Unknown index="28"/>
      <Unknown index="29"/>
      <Unknown index="30"/>
      <Unknown index="31"/>
      <Unknown index="32"/>
      <Unknown index="33"/>
      <Unknown index="34"/>
      <Unknown index="35"/>
      <Unknown index="36"/>
      <Unknown index="37"/>
      <Unknown index="38"/>
      <Unknown index="39"/>
      <Unknown index="40"/>
      <Unknown index="41"/>
      <Unknown index="42"/>
      <Unknown index="43"/>
      <Unknown index="44"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
