<?xml version="1.0" encoding="UTF-8"?>
<!-- Generated from the variables table src/fmus/wheelset_track.rs by fmu-build; do not edit. -->
<fmiModelDescription
  fmiVersion="2.0"
  modelName="WheelsetTrack"
  guid="{1c546398-5836-13df-1dae-65d6031ec970}"
  description="Four wheelsets with bounce and roll on the complete track: two UIC 54 rails on bi-block or monoblock sleepers, a Hertz contact and a flat per wheel, every contact solved together every Newmark step"
  version="0.1.0"
  license="MIT OR Apache-2.0"
  generationTool="wheelrail fmu-build 0.1.0"
  variableNamingConvention="structured">
  <CoSimulation modelIdentifier="WheelsetTrack" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="true" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
  <UnitDefinitions>
    <Unit name="kg"><BaseUnit kg="1"/></Unit>
    <Unit name="m"><BaseUnit m="1"/></Unit>
    <Unit name="s"><BaseUnit s="1"/></Unit>
    <Unit name="m/s"><BaseUnit m="1" s="-1"/></Unit>
    <Unit name="N"><BaseUnit kg="1" m="1" s="-2"/></Unit>
    <Unit name="N/m"><BaseUnit kg="1" s="-2"/></Unit>
    <Unit name="N.s/m"><BaseUnit kg="1" s="-1"/></Unit>
    <Unit name="kg/m"><BaseUnit kg="1" m="-1"/></Unit>
    <Unit name="kg/m3"><BaseUnit kg="1" m="-3"/></Unit>
    <Unit name="Pa"><BaseUnit kg="1" m="-1" s="-2"/></Unit>
    <Unit name="m4"><BaseUnit m="4"/></Unit>
    <Unit name="N.m2"><BaseUnit kg="1" m="3" s="-2"/></Unit>
    <!-- N/m1.5 = kg.m^-0.5.s^-2: no integer BaseUnit exists, so none is declared -->
    <Unit name="N/m1.5"/>
    <Unit name="1"><BaseUnit/></Unit>
    <Unit name="kg.m2"><BaseUnit kg="1" m="2"/></Unit>
    <Unit name="m/s2"><BaseUnit m="1" s="-2"/></Unit>
    <Unit name="rad"><BaseUnit/></Unit>
    <Unit name="rad/s2"><BaseUnit s="-2"/></Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <SimpleType name="TrackModel">
      <Enumeration>
        <Item name="discrete" value="1" description="finite-element rail on discrete supports"/>
        <Item name="continuous" value="2" description="infinite Euler beam on continuous layers (analytical)"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="BeamTheory">
      <Enumeration>
        <Item name="euler" value="1" description="Euler-Bernoulli beam"/>
        <Item name="timoshenko" value="2" description="Timoshenko beam (shear and rotary inertia)"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="FlatShape">
      <Enumeration>
        <Item name="rounded" value="1" description="rounded flat d/2 (1 - cos 2 pi u / l)"/>
        <Item name="new" value="2" description="new flat: straight chord of length l"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="FlatInput">
      <Enumeration>
        <Item name="profile" value="1" description="the flat&apos;s profile in the Hertz spring"/>
        <Item name="trajectory" value="2" description="wheel-centre trajectory over the flat on a rigid rail"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="IrregularitySpectrum">
      <Enumeration>
        <Item name="none" value="1" description="no track irregularity (perfect rail)"/>
        <Item name="germanLow" value="2" description="German low interference spectrum"/>
        <Item name="germanHigh" value="3" description="German high interference spectrum"/>
        <Item name="fra" value="4" description="US FRA spectrum of class irregularity.fraClass"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="TrackSupport">
      <Enumeration>
        <Item name="discrete" value="1" description="a block (bi-block&apos;s block, monoblock&apos;s half sleeper) under each rail seat"/>
        <Item name="slab" value="2" description="a slab: a beam under the rail on a bearing at each rail seat"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="SleeperType">
      <Enumeration>
        <Item name="biBlock" value="1" description="two blocks, each on its own layers, tied by a bar (sleeper.tieBarStiffness)"/>
        <Item name="monoblock" value="2" description="one rigid sleeper with bounce and roll (sleeper.mass, sleeper.rollInertia)"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="VehicleModel">
      <Enumeration>
        <Item name="none" value="1" description="no vehicle: the bogie-side inputs drive the primary suspensions"/>
        <Item name="car" value="2" description="the half coach (car body, two bogie frames) on the four wheels"/>
      </Enumeration>
    </SimpleType>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logStatusError" description="Calls that return fmi2Error or fmi2Fatal, with the reason (always logged)"/>
    <Category name="logStatusWarning" description="Calls that return fmi2Warning"/>
    <Category name="logCalls" description="Every fmi2 call, with its arguments"/>
    <Category name="logEvents" description="State-machine transitions, loss and recovery of each wheel&apos;s contact"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="0.02" stepSize="0.0001"/>
  <ModelVariables>
    <!-- 1 -->
    <ScalarVariable name="wheel.radius" valueReference="2" description="Wheel rolling radius R_w [m]; sets the flat&apos;s recurrence 2 pi R_w. Changing it does not change contact.hertzConstant" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" start="0.39"/>
    </ScalarVariable>
    <!-- 2 -->
    <ScalarVariable name="suspension.stiffness" valueReference="3" description="Primary suspension stiffness k_r [N/m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="0" start="2210000"/>
    </ScalarVariable>
    <!-- 3 -->
    <ScalarVariable name="suspension.damping" valueReference="4" description="Primary suspension damping c_r [N.s/m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0" start="165960"/>
    </ScalarVariable>
    <!-- 4 -->
    <ScalarVariable name="rail.massPerLength" valueReference="5" description="Rail mass per length m (UIC 54) [kg/m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg/m" min="0" start="54.4"/>
    </ScalarVariable>
    <!-- 5 -->
    <ScalarVariable name="rail.youngsModulus" valueReference="6" description="Rail Young&apos;s modulus E [Pa]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" min="0" start="2.1e11"/>
    </ScalarVariable>
    <!-- 6 -->
    <ScalarVariable name="rail.poissonRatio" valueReference="7" description="Rail Poisson&apos;s ratio nu [1] (Timoshenko shear modulus G = E/(2(1+nu)))" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1" max="0.5" start="0.3"/>
    </ScalarVariable>
    <!-- 7 -->
    <ScalarVariable name="rail.secondMomentOfArea" valueReference="8" description="Rail second moment of area, vertical bending, I [m4]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m4" min="0" start="2.346e-5"/>
    </ScalarVariable>
    <!-- 8 -->
    <ScalarVariable name="pad.stiffness" valueReference="9" description="Rail pad stiffness k_p [N/m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="0" start="1.152e8"/>
    </ScalarVariable>
    <!-- 9 -->
    <ScalarVariable name="pad.damping" valueReference="10" description="Rail pad damping c_p [N.s/m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0" start="9000"/>
    </ScalarVariable>
    <!-- 10 -->
    <ScalarVariable name="block.mass" valueReference="11" description="Concrete block mass m_b (one block of the bi-block sleeper) [kg]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0" start="94.8"/>
    </ScalarVariable>
    <!-- 11 -->
    <ScalarVariable name="ballast.stiffness" valueReference="12" description="Under-block layer stiffness k_b per rail seat [N/m] (slab track: the bearing under the slab)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="0" start="1.758e7"/>
    </ScalarVariable>
    <!-- 12 -->
    <ScalarVariable name="ballast.damping" valueReference="13" description="Under-block layer damping c_b per rail seat [N.s/m] (slab track: the bearing under the slab)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0" start="8000"/>
    </ScalarVariable>
    <!-- 13 -->
    <ScalarVariable name="ballast.mass" valueReference="39" description="Ballast mass under each rail seat m_bl [kg], on the subgrade (0 = no such layer: the ballast layer stands on the ground)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0" start="0"/>
    </ScalarVariable>
    <!-- 14 -->
    <ScalarVariable name="ballast.shearStiffness" valueReference="40" description="Shear stiffness k_w between neighbouring ballast masses [N/m] (with ballast.mass &gt; 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="0" start="0"/>
    </ScalarVariable>
    <!-- 15 -->
    <ScalarVariable name="ballast.shearDamping" valueReference="41" description="Shear damping c_w between neighbouring ballast masses [N.s/m] (with ballast.mass &gt; 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0" start="0"/>
    </ScalarVariable>
    <!-- 16 -->
    <ScalarVariable name="subgrade.stiffness" valueReference="42" description="Subgrade stiffness k_f under each ballast mass [N/m] (&gt; 0 with ballast.mass &gt; 0; unused without)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="0" start="0"/>
    </ScalarVariable>
    <!-- 17 -->
    <ScalarVariable name="subgrade.damping" valueReference="43" description="Subgrade damping c_f under each ballast mass [N.s/m] (with ballast.mass &gt; 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0" start="0"/>
    </ScalarVariable>
    <!-- 18 -->
    <ScalarVariable name="track.support" valueReference="44" description="What the rail pads sit on: 1 a block per rail seat, 2 a slab (a beam under the rail on a bearing per rail seat)" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="TrackSupport" start="1"/>
    </ScalarVariable>
    <!-- 19 -->
    <ScalarVariable name="slab.massPerLength" valueReference="45" description="Slab mass per length under one rail m&apos;_s [kg/m] (track.support = slab)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg/m" min="0" start="1050"/>
    </ScalarVariable>
    <!-- 20 -->
    <ScalarVariable name="slab.bendingStiffness" valueReference="46" description="Slab bending stiffness under one rail E_s I_s [N.m2] (track.support = slab)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m2" min="0" start="1.071e8"/>
    </ScalarVariable>
    <!-- 21 -->
    <ScalarVariable name="slab.length" valueReference="47" description="Length of one slab [m], a whole number of bays, free joints at bay boundaries (0 = continuous; moving contacts need 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" start="0"/>
    </ScalarVariable>
    <!-- 22 -->
    <ScalarVariable name="track.supportSpacing" valueReference="14" description="Support (sleeper) spacing a [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.05" max="5" start="0.6"/>
    </ScalarVariable>
    <!-- 23 -->
    <ScalarVariable name="track.supportCount" valueReference="15" description="Number of supports N of the track proper, where the wheel runs; track.absorbingBays more are added beyond each end, and the rail is (N + 2 absorbingBays) a long with half a bay beyond each end support [1]" causality="parameter" variability="fixed" initial="exact">
      <Integer min="4" max="2000" start="44"/>
    </ScalarVariable>
    <!-- 24 -->
    <ScalarVariable name="track.elementsPerBay" valueReference="16" description="Rail beam elements per bay; even, so each support sits on a node [1]" causality="parameter" variability="fixed" initial="exact">
      <Integer min="2" max="64" start="4"/>
    </ScalarVariable>
    <!-- 25 -->
    <ScalarVariable name="track.absorbingBays" valueReference="32" description="Absorbing supports added beyond each end, with damping ramping up so waves leaving the track do not come back to the wheel; 0 = plain free ends [1]" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="200" start="12"/>
    </ScalarVariable>
    <!-- 26 -->
    <ScalarVariable name="contact.hertzConstant" valueReference="17" description="Hertz constant k_H in F = k_H delta^1.5 [N/m1.5]; default from Hertz theory for R_w = 0.39 m on a 0.30 m rail head, not recomputed when wheel.radius changes" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m1.5" min="0" max="1e14" start="9e10"/>
    </ScalarVariable>
    <!-- 27 -->
    <ScalarVariable name="contact.position" valueReference="18" description="Contact point in the central bay as a fraction of the bay from its support: 0 above a support, 0.5 mid-span [1]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" max="1" start="0.5"/>
    </ScalarVariable>
    <!-- 28 -->
    <ScalarVariable name="flat.length" valueReference="20" description="Flat length l along the tread [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" start="0.025"/>
    </ScalarVariable>
    <!-- 29 -->
    <ScalarVariable name="flat.startDistance" valueReference="21" description="Rolled distance s0 at which the flat&apos;s leading edge first reaches the contact [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" start="0.1"/>
    </ScalarVariable>
    <!-- 30 -->
    <ScalarVariable name="solver.timeStep" valueReference="22" description="Largest internal Newmark time step dt [s]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="1e-8" max="0.01" start="1e-4"/>
    </ScalarVariable>
    <!-- 31 -->
    <ScalarVariable name="solver.newmarkGamma" valueReference="23" description="Newmark gamma [1] (1/2: no numerical damping)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.5" max="1" start="0.5"/>
    </ScalarVariable>
    <!-- 32 -->
    <ScalarVariable name="solver.newmarkBeta" valueReference="24" description="Newmark beta [1] (1/4 with gamma 1/2: average acceleration)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.25" max="0.5" start="0.25"/>
    </ScalarVariable>
    <!-- 33 -->
    <ScalarVariable name="rail.density" valueReference="25" description="Rail steel density [kg/m3] (Timoshenko shear area A = massPerLength / density)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg/m3" min="0" start="7850"/>
    </ScalarVariable>
    <!-- 34 -->
    <ScalarVariable name="rail.shearFactor" valueReference="26" description="Timoshenko shear factor kappa [1]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" max="1" start="0.4"/>
    </ScalarVariable>
    <!-- 35 -->
    <ScalarVariable name="rail.beam" valueReference="27" description="Rail beam theory: 1 Euler-Bernoulli, 2 Timoshenko" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="BeamTheory" start="1"/>
    </ScalarVariable>
    <!-- 36 -->
    <ScalarVariable name="track.model" valueReference="28" description="Track model: 1 discrete FE, 2 continuous analytical" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="TrackModel" start="1"/>
    </ScalarVariable>
    <!-- 37 -->
    <ScalarVariable name="contact.moving" valueReference="29" description="Whether the contact point travels along the rail at the wheel&apos;s speed (endless track)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- 38 -->
    <ScalarVariable name="flat.shape" valueReference="30" description="Flat shape: 1 rounded, 2 new (chord; flat.depth unused)" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="FlatShape" start="1"/>
    </ScalarVariable>
    <!-- 39 -->
    <ScalarVariable name="flat.input" valueReference="31" description="How the flat enters the contact: 1 profile, 2 wheel-centre trajectory" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="FlatInput" start="1"/>
    </ScalarVariable>
    <!-- 40 -->
    <ScalarVariable name="irregularity.spectrum" valueReference="33" description="Spectrum of the random vertical track irregularity, one-sided in m2/(rad/m): 1 none, 2 German low interference, 3 German high interference, 4 US FRA class irregularity.fraClass" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="IrregularitySpectrum" start="1"/>
    </ScalarVariable>
    <!-- 41 -->
    <ScalarVariable name="irregularity.fraClass" valueReference="34" description="US FRA track class of the irregularity spectrum, 1 (worst) to 6 (best) [1]; used when irregularity.spectrum = fra" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="6" start="6"/>
    </ScalarVariable>
    <!-- 42 -->
    <ScalarVariable name="irregularity.seed" valueReference="35" description="Seed of the irregularity&apos;s random phases, any Integer [1]; the same seed gives the same rail bit for bit" causality="parameter" variability="fixed" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <!-- 43 -->
    <ScalarVariable name="irregularity.minWavelength" valueReference="36" description="Shortest wavelength of the track irregularity lambda_min [m]; below irregularity.maxWavelength" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" start="1"/>
    </ScalarVariable>
    <!-- 44 -->
    <ScalarVariable name="irregularity.maxWavelength" valueReference="37" description="Longest wavelength of the track irregularity lambda_max [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" start="120"/>
    </ScalarVariable>
    <!-- 45 -->
    <ScalarVariable name="irregularity.scale" valueReference="38" description="Factor on the track irregularity&apos;s amplitude [1] (variance times its square; 0 = none)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" start="1"/>
    </ScalarVariable>
    <!-- 46 -->
    <ScalarVariable name="speed" valueReference="100" description="Train speed v [m/s]" causality="input" variability="continuous">
      <Real unit="m/s" min="0" max="150" start="18"/>
    </ScalarVariable>
    <!-- 47 -->
    <ScalarVariable name="distance" valueReference="209" description="Rolled distance s [m]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 48 -->
    <ScalarVariable name="groundForce" valueReference="211" description="Total force the track passes into the ground under both rails, every rail seat&apos;s lowest layer, downward positive [N]" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 49 -->
    <ScalarVariable name="sleeper.type" valueReference="80" description="What joins a support&apos;s two rail seats: 1 bi-block (two blocks tied by a bar), 2 monoblock (a rigid sleeper with bounce and roll)" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="SleeperType" start="1"/>
    </ScalarVariable>
    <!-- 50 -->
    <ScalarVariable name="sleeper.tieBarStiffness" valueReference="81" description="Bi-block tie bar as a shear spring between the two blocks k_t [N/m] (0: independent blocks)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="0" start="1500000"/>
    </ScalarVariable>
    <!-- 51 -->
    <ScalarVariable name="sleeper.mass" valueReference="82" description="Monoblock sleeper mass m_s [kg]; each rail seat carries m_s/2 in place of block.mass" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="2.2250738585072014e-308" start="251"/>
    </ScalarVariable>
    <!-- 52 -->
    <ScalarVariable name="sleeper.rollInertia" valueReference="83" description="Monoblock sleeper roll inertia about its centre I_s [kg.m2] (default: a uniform 2.6 m sleeper, m_s L^2/12)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="2.2250738585072014e-308" start="141.39666666666668"/>
    </ScalarVariable>
    <!-- 53 -->
    <ScalarVariable name="wheelset.mass" valueReference="84" description="Wheelset mass m, both wheels and the axle [kg]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="2.2250738585072014e-308" start="622"/>
    </ScalarVariable>
    <!-- 54 -->
    <ScalarVariable name="wheelset.rollInertia" valueReference="85" description="Wheelset roll inertia about its centre I [kg.m2] (the Manchester benchmark&apos;s ratio I/m = 0.62 m2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="2.2250738585072014e-308" start="384"/>
    </ScalarVariable>
    <!-- 55 -->
    <ScalarVariable name="slab.width" valueReference="88" description="Slab track: width B of the slab under both rails [m]; its roll inertia and its bending in roll scale by B^2/(12 b^2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="1.5" start="2.8"/>
    </ScalarVariable>
    <!-- 56 -->
    <ScalarVariable name="slab.torsionalStiffness" valueReference="89" description="Slab track: torsional stiffness G J of the slab under both rails [N.m2] (default: the 2.8 m x 0.3 m concrete slab)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m2" min="0" start="3.33e8"/>
    </ScalarVariable>
    <!-- 57 -->
    <ScalarVariable name="suspension.lateralSemiSpacing" valueReference="86" description="Lateral semi-spacing a of the primary suspensions, each at +-a from the track centre [m] (the wheels run at +-0.75 m)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.05" start="1"/>
    </ScalarVariable>
    <!-- 58 -->
    <ScalarVariable name="irregularity.crossLevel" valueReference="87" description="Whether the rails carry the German cross-level spectrum besides the vertical profile (left z_v + b theta, right z_v - b theta; German spectra only)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- 59 -->
    <ScalarVariable name="wheelset[1].offset" valueReference="1050" description="Distance of wheelset 1 behind wheelset 1 along the direction of travel [m] (wheelset 1: 0; increasing)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" start="0"/>
    </ScalarVariable>
    <!-- 60 -->
    <ScalarVariable name="wheelset[1].left.flat.depth" valueReference="1019" description="Rounded flat depth d of wheelset 1&apos;s left wheel [m] (0 = a round wheel)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" start="2e-4"/>
    </ScalarVariable>
    <!-- 61 -->
    <ScalarVariable name="wheelset[1].right.flat.depth" valueReference="2019" description="Rounded flat depth d of wheelset 1&apos;s right wheel [m] (0 = a round wheel)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" start="0"/>
    </ScalarVariable>
    <!-- 62 -->
    <ScalarVariable name="wheelset[1].displacement" valueReference="1060" description="Bounce z of wheelset 1, the mean of its wheels&apos; displacements, downward positive [m]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 63 -->
    <ScalarVariable name="wheelset[1].roll" valueReference="1061" description="Roll phi of wheelset 1, positive when its left wheel is lower: (z_left - z_right)/(2 b), b = 0.75 m [rad]" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 64 -->
    <ScalarVariable name="wheelset[2].offset" valueReference="3050" description="Distance of wheelset 2 behind wheelset 1 along the direction of travel [m] (wheelset 1: 0; increasing)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" start="2.5"/>
    </ScalarVariable>
    <!-- 65 -->
    <ScalarVariable name="wheelset[2].left.flat.depth" valueReference="3019" description="Rounded flat depth d of wheelset 2&apos;s left wheel [m] (0 = a round wheel)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" start="0"/>
    </ScalarVariable>
    <!-- 66 -->
    <ScalarVariable name="wheelset[2].right.flat.depth" valueReference="4019" description="Rounded flat depth d of wheelset 2&apos;s right wheel [m] (0 = a round wheel)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" start="0"/>
    </ScalarVariable>
    <!-- 67 -->
    <ScalarVariable name="wheelset[2].displacement" valueReference="3060" description="Bounce z of wheelset 2, the mean of its wheels&apos; displacements, downward positive [m]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 68 -->
    <ScalarVariable name="wheelset[2].roll" valueReference="3061" description="Roll phi of wheelset 2, positive when its left wheel is lower: (z_left - z_right)/(2 b), b = 0.75 m [rad]" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 69 -->
    <ScalarVariable name="wheelset[3].offset" valueReference="5050" description="Distance of wheelset 3 behind wheelset 1 along the direction of travel [m] (wheelset 1: 0; increasing)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" start="19"/>
    </ScalarVariable>
    <!-- 70 -->
    <ScalarVariable name="wheelset[3].left.flat.depth" valueReference="5019" description="Rounded flat depth d of wheelset 3&apos;s left wheel [m] (0 = a round wheel)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" start="0"/>
    </ScalarVariable>
    <!-- 71 -->
    <ScalarVariable name="wheelset[3].right.flat.depth" valueReference="6019" description="Rounded flat depth d of wheelset 3&apos;s right wheel [m] (0 = a round wheel)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" start="0"/>
    </ScalarVariable>
    <!-- 72 -->
    <ScalarVariable name="wheelset[3].displacement" valueReference="5060" description="Bounce z of wheelset 3, the mean of its wheels&apos; displacements, downward positive [m]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 73 -->
    <ScalarVariable name="wheelset[3].roll" valueReference="5061" description="Roll phi of wheelset 3, positive when its left wheel is lower: (z_left - z_right)/(2 b), b = 0.75 m [rad]" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 74 -->
    <ScalarVariable name="wheelset[4].offset" valueReference="7050" description="Distance of wheelset 4 behind wheelset 1 along the direction of travel [m] (wheelset 1: 0; increasing)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" start="21.5"/>
    </ScalarVariable>
    <!-- 75 -->
    <ScalarVariable name="wheelset[4].left.flat.depth" valueReference="7019" description="Rounded flat depth d of wheelset 4&apos;s left wheel [m] (0 = a round wheel)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" start="0"/>
    </ScalarVariable>
    <!-- 76 -->
    <ScalarVariable name="wheelset[4].right.flat.depth" valueReference="8019" description="Rounded flat depth d of wheelset 4&apos;s right wheel [m] (0 = a round wheel)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" start="0"/>
    </ScalarVariable>
    <!-- 77 -->
    <ScalarVariable name="wheelset[4].displacement" valueReference="7060" description="Bounce z of wheelset 4, the mean of its wheels&apos; displacements, downward positive [m]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 78 -->
    <ScalarVariable name="wheelset[4].roll" valueReference="7061" description="Roll phi of wheelset 4, positive when its left wheel is lower: (z_left - z_right)/(2 b), b = 0.75 m [rad]" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 79 -->
    <ScalarVariable name="wheelset[1].left.staticLoad" valueReference="1101" description="Static load Q of wheelset 1&apos;s left wheel on the rail, wheel weight included [N]" causality="input" variability="continuous">
      <Real unit="N" min="0" max="1e7" start="61128.6"/>
    </ScalarVariable>
    <!-- 80 -->
    <ScalarVariable name="wheelset[1].left.bogieDisplacement" valueReference="1102" description="Vertical displacement of the bogie point at wheelset 1&apos;s left wheel&apos;s primary suspension (+-suspension.lateralSemiSpacing), downward positive [m]" causality="input" variability="continuous">
      <Real unit="m" min="-1" max="1" start="0"/>
    </ScalarVariable>
    <!-- 81 -->
    <ScalarVariable name="wheelset[1].left.bogieVelocity" valueReference="1103" description="Vertical velocity of the bogie point at wheelset 1&apos;s left wheel&apos;s primary suspension, downward positive [m/s]" causality="input" variability="continuous">
      <Real unit="m/s" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <!-- 82 -->
    <ScalarVariable name="wheelset[1].left.railIrregularity" valueReference="1104" description="External irregularity r at wheelset 1&apos;s left wheel&apos;s contact, positive = dip [m]" causality="input" variability="continuous">
      <Real unit="m" min="-1" max="1" start="0"/>
    </ScalarVariable>
    <!-- 83 -->
    <ScalarVariable name="wheelset[1].left.contactForce" valueReference="1200" description="Vertical contact force F_c of wheelset 1&apos;s left wheel, compression positive [N]" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 84 -->
    <ScalarVariable name="wheelset[1].left.wheelDisplacement" valueReference="1201" description="Displacement z_w of wheelset 1&apos;s left wheel, downward positive from the unloaded touching position [m]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 85 -->
    <ScalarVariable name="wheelset[1].left.railDisplacement" valueReference="1202" description="Rail displacement under wheelset 1&apos;s left wheel, downward positive [m]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 86 -->
    <ScalarVariable name="wheelset[1].left.contactDeflection" valueReference="1203" description="Hertz deflection delta of wheelset 1&apos;s left wheel, negative while separated [m]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 87 -->
    <ScalarVariable name="wheelset[1].left.wheelVelocity" valueReference="1204" description="Vertical velocity of wheelset 1&apos;s left wheel, downward positive [m/s]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 88 -->
    <ScalarVariable name="wheelset[1].left.suspensionForce" valueReference="1205" description="Force P of static load and primary suspension on wheelset 1&apos;s left wheel&apos;s side of the wheelset, in its spring at +-lateralSemiSpacing, downward positive [N]" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 89 -->
    <ScalarVariable name="wheelset[1].left.irregularity" valueReference="1208" description="Irregularity seen at wheelset 1&apos;s left wheel&apos;s contact now: its flat plus its railIrregularity [m]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 90 -->
    <ScalarVariable name="wheelset[1].left.contactLost" valueReference="1210" description="True while wheelset 1&apos;s left wheel is in the air (contact force zero)" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- 91 -->
    <ScalarVariable name="wheelset[1].right.staticLoad" valueReference="2101" description="Static load Q of wheelset 1&apos;s right wheel on the rail, wheel weight included [N]" causality="input" variability="continuous">
      <Real unit="N" min="0" max="1e7" start="61128.6"/>
    </ScalarVariable>
    <!-- 92 -->
    <ScalarVariable name="wheelset[1].right.bogieDisplacement" valueReference="2102" description="Vertical displacement of the bogie point at wheelset 1&apos;s right wheel&apos;s primary suspension (+-suspension.lateralSemiSpacing), downward positive [m]" causality="input" variability="continuous">
      <Real unit="m" min="-1" max="1" start="0"/>
    </ScalarVariable>
    <!-- 93 -->
    <ScalarVariable name="wheelset[1].right.bogieVelocity" valueReference="2103" description="Vertical velocity of the bogie point at wheelset 1&apos;s right wheel&apos;s primary suspension, downward positive [m/s]" causality="input" variability="continuous">
      <Real unit="m/s" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <!-- 94 -->
    <ScalarVariable name="wheelset[1].right.railIrregularity" valueReference="2104" description="External irregularity r at wheelset 1&apos;s right wheel&apos;s contact, positive = dip [m]" causality="input" variability="continuous">
      <Real unit="m" min="-1" max="1" start="0"/>
    </ScalarVariable>
    <!-- 95 -->
    <ScalarVariable name="wheelset[1].right.contactForce" valueReference="2200" description="Vertical contact force F_c of wheelset 1&apos;s right wheel, compression positive [N]" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 96 -->
    <ScalarVariable name="wheelset[1].right.wheelDisplacement" valueReference="2201" description="Displacement z_w of wheelset 1&apos;s right wheel, downward positive from the unloaded touching position [m]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 97 -->
    <ScalarVariable name="wheelset[1].right.railDisplacement" valueReference="2202" description="Rail displacement under wheelset 1&apos;s right wheel, downward positive [m]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 98 -->
    <ScalarVariable name="wheelset[1].right.contactDeflection" valueReference="2203" description="Hertz deflection delta of wheelset 1&apos;s right wheel, negative while separated [m]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 99 -->
    <ScalarVariable name="wheelset[1].right.wheelVelocity" valueReference="2204" description="Vertical velocity of wheelset 1&apos;s right wheel, downward positive [m/s]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 100 -->
    <ScalarVariable name="wheelset[1].right.suspensionForce" valueReference="2205" description="Force P of static load and primary suspension on wheelset 1&apos;s right wheel&apos;s side of the wheelset, in its spring at +-lateralSemiSpacing, downward positive [N]" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 101 -->
    <ScalarVariable name="wheelset[1].right.irregularity" valueReference="2208" description="Irregularity seen at wheelset 1&apos;s right wheel&apos;s contact now: its flat plus its railIrregularity [m]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 102 -->
    <ScalarVariable name="wheelset[1].right.contactLost" valueReference="2210" description="True while wheelset 1&apos;s right wheel is in the air (contact force zero)" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- 103 -->
    <ScalarVariable name="wheelset[2].left.staticLoad" valueReference="3101" description="Static load Q of wheelset 2&apos;s left wheel on the rail, wheel weight included [N]" causality="input" variability="continuous">
      <Real unit="N" min="0" max="1e7" start="61128.6"/>
    </ScalarVariable>
    <!-- 104 -->
    <ScalarVariable name="wheelset[2].left.bogieDisplacement" valueReference="3102" description="Vertical displacement of the bogie point at wheelset 2&apos;s left wheel&apos;s primary suspension (+-suspension.lateralSemiSpacing), downward positive [m]" causality="input" variability="continuous">
      <Real unit="m" min="-1" max="1" start="0"/>
    </ScalarVariable>
    <!-- 105 -->
    <ScalarVariable name="wheelset[2].left.bogieVelocity" valueReference="3103" description="Vertical velocity of the bogie point at wheelset 2&apos;s left wheel&apos;s primary suspension, downward positive [m/s]" causality="input" variability="continuous">
      <Real unit="m/s" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <!-- 106 -->
    <ScalarVariable name="wheelset[2].left.railIrregularity" valueReference="3104" description="External irregularity r at wheelset 2&apos;s left wheel&apos;s contact, positive = dip [m]" causality="input" variability="continuous">
      <Real unit="m" min="-1" max="1" start="0"/>
    </ScalarVariable>
    <!-- 107 -->
    <ScalarVariable name="wheelset[2].left.contactForce" valueReference="3200" description="Vertical contact force F_c of wheelset 2&apos;s left wheel, compression positive [N]" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 108 -->
    <ScalarVariable name="wheelset[2].left.wheelDisplacement" valueReference="3201" description="Displacement z_w of wheelset 2&apos;s left wheel, downward positive from the unloaded touching position [m]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 109 -->
    <ScalarVariable name="wheelset[2].left.railDisplacement" valueReference="3202" description="Rail displacement under wheelset 2&apos;s left wheel, downward positive [m]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 110 -->
    <ScalarVariable name="wheelset[2].left.contactDeflection" valueReference="3203" description="Hertz deflection delta of wheelset 2&apos;s left wheel, negative while separated [m]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 111 -->
    <ScalarVariable name="wheelset[2].left.wheelVelocity" valueReference="3204" description="Vertical velocity of wheelset 2&apos;s left wheel, downward positive [m/s]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 112 -->
    <ScalarVariable name="wheelset[2].left.suspensionForce" valueReference="3205" description="Force P of static load and primary suspension on wheelset 2&apos;s left wheel&apos;s side of the wheelset, in its spring at +-lateralSemiSpacing, downward positive [N]" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 113 -->
    <ScalarVariable name="wheelset[2].left.irregularity" valueReference="3208" description="Irregularity seen at wheelset 2&apos;s left wheel&apos;s contact now: its flat plus its railIrregularity [m]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 114 -->
    <ScalarVariable name="wheelset[2].left.contactLost" valueReference="3210" description="True while wheelset 2&apos;s left wheel is in the air (contact force zero)" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- 115 -->
    <ScalarVariable name="wheelset[2].right.staticLoad" valueReference="4101" description="Static load Q of wheelset 2&apos;s right wheel on the rail, wheel weight included [N]" causality="input" variability="continuous">
      <Real unit="N" min="0" max="1e7" start="61128.6"/>
    </ScalarVariable>
    <!-- 116 -->
    <ScalarVariable name="wheelset[2].right.bogieDisplacement" valueReference="4102" description="Vertical displacement of the bogie point at wheelset 2&apos;s right wheel&apos;s primary suspension (+-suspension.lateralSemiSpacing), downward positive [m]" causality="input" variability="continuous">
      <Real unit="m" min="-1" max="1" start="0"/>
    </ScalarVariable>
    <!-- 117 -->
    <ScalarVariable name="wheelset[2].right.bogieVelocity" valueReference="4103" description="Vertical velocity of the bogie point at wheelset 2&apos;s right wheel&apos;s primary suspension, downward positive [m/s]" causality="input" variability="continuous">
      <Real unit="m/s" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <!-- 118 -->
    <ScalarVariable name="wheelset[2].right.railIrregularity" valueReference="4104" description="External irregularity r at wheelset 2&apos;s right wheel&apos;s contact, positive = dip [m]" causality="input" variability="continuous">
      <Real unit="m" min="-1" max="1" start="0"/>
    </ScalarVariable>
    <!-- 119 -->
    <ScalarVariable name="wheelset[2].right.contactForce" valueReference="4200" description="Vertical contact force F_c of wheelset 2&apos;s right wheel, compression positive [N]" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 120 -->
    <ScalarVariable name="wheelset[2].right.wheelDisplacement" valueReference="4201" description="Displacement z_w of wheelset 2&apos;s right wheel, downward positive from the unloaded touching position [m]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 121 -->
    <ScalarVariable name="wheelset[2].right.railDisplacement" valueReference="4202" description="Rail displacement under wheelset 2&apos;s right wheel, downward positive [m]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 122 -->
    <ScalarVariable name="wheelset[2].right.contactDeflection" valueReference="4203" description="Hertz deflection delta of wheelset 2&apos;s right wheel, negative while separated [m]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 123 -->
    <ScalarVariable name="wheelset[2].right.wheelVelocity" valueReference="4204" description="Vertical velocity of wheelset 2&apos;s right wheel, downward positive [m/s]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 124 -->
    <ScalarVariable name="wheelset[2].right.suspensionForce" valueReference="4205" description="Force P of static load and primary suspension on wheelset 2&apos;s right wheel&apos;s side of the wheelset, in its spring at +-lateralSemiSpacing, downward positive [N]" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 125 -->
    <ScalarVariable name="wheelset[2].right.irregularity" valueReference="4208" description="Irregularity seen at wheelset 2&apos;s right wheel&apos;s contact now: its flat plus its railIrregularity [m]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 126 -->
    <ScalarVariable name="wheelset[2].right.contactLost" valueReference="4210" description="True while wheelset 2&apos;s right wheel is in the air (contact force zero)" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- 127 -->
    <ScalarVariable name="wheelset[3].left.staticLoad" valueReference="5101" description="Static load Q of wheelset 3&apos;s left wheel on the rail, wheel weight included [N]" causality="input" variability="continuous">
      <Real unit="N" min="0" max="1e7" start="61128.6"/>
    </ScalarVariable>
    <!-- 128 -->
    <ScalarVariable name="wheelset[3].left.bogieDisplacement" valueReference="5102" description="Vertical displacement of the bogie point at wheelset 3&apos;s left wheel&apos;s primary suspension (+-suspension.lateralSemiSpacing), downward positive [m]" causality="input" variability="continuous">
      <Real unit="m" min="-1" max="1" start="0"/>
    </ScalarVariable>
    <!-- 129 -->
    <ScalarVariable name="wheelset[3].left.bogieVelocity" valueReference="5103" description="Vertical velocity of the bogie point at wheelset 3&apos;s left wheel&apos;s primary suspension, downward positive [m/s]" causality="input" variability="continuous">
      <Real unit="m/s" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <!-- 130 -->
    <ScalarVariable name="wheelset[3].left.railIrregularity" valueReference="5104" description="External irregularity r at wheelset 3&apos;s left wheel&apos;s contact, positive = dip [m]" causality="input" variability="continuous">
      <Real unit="m" min="-1" max="1" start="0"/>
    </ScalarVariable>
    <!-- 131 -->
    <ScalarVariable name="wheelset[3].left.contactForce" valueReference="5200" description="Vertical contact force F_c of wheelset 3&apos;s left wheel, compression positive [N]" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 132 -->
    <ScalarVariable name="wheelset[3].left.wheelDisplacement" valueReference="5201" description="Displacement z_w of wheelset 3&apos;s left wheel, downward positive from the unloaded touching position [m]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 133 -->
    <ScalarVariable name="wheelset[3].left.railDisplacement" valueReference="5202" description="Rail displacement under wheelset 3&apos;s left wheel, downward positive [m]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 134 -->
    <ScalarVariable name="wheelset[3].left.contactDeflection" valueReference="5203" description="Hertz deflection delta of wheelset 3&apos;s left wheel, negative while separated [m]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 135 -->
    <ScalarVariable name="wheelset[3].left.wheelVelocity" valueReference="5204" description="Vertical velocity of wheelset 3&apos;s left wheel, downward positive [m/s]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 136 -->
    <ScalarVariable name="wheelset[3].left.suspensionForce" valueReference="5205" description="Force P of static load and primary suspension on wheelset 3&apos;s left wheel&apos;s side of the wheelset, in its spring at +-lateralSemiSpacing, downward positive [N]" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 137 -->
    <ScalarVariable name="wheelset[3].left.irregularity" valueReference="5208" description="Irregularity seen at wheelset 3&apos;s left wheel&apos;s contact now: its flat plus its railIrregularity [m]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 138 -->
    <ScalarVariable name="wheelset[3].left.contactLost" valueReference="5210" description="True while wheelset 3&apos;s left wheel is in the air (contact force zero)" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- 139 -->
    <ScalarVariable name="wheelset[3].right.staticLoad" valueReference="6101" description="Static load Q of wheelset 3&apos;s right wheel on the rail, wheel weight included [N]" causality="input" variability="continuous">
      <Real unit="N" min="0" max="1e7" start="61128.6"/>
    </ScalarVariable>
    <!-- 140 -->
    <ScalarVariable name="wheelset[3].right.bogieDisplacement" valueReference="6102" description="Vertical displacement of the bogie point at wheelset 3&apos;s right wheel&apos;s primary suspension (+-suspension.lateralSemiSpacing), downward positive [m]" causality="input" variability="continuous">
      <Real unit="m" min="-1" max="1" start="0"/>
    </ScalarVariable>
    <!-- 141 -->
    <ScalarVariable name="wheelset[3].right.bogieVelocity" valueReference="6103" description="Vertical velocity of the bogie point at wheelset 3&apos;s right wheel&apos;s primary suspension, downward positive [m/s]" causality="input" variability="continuous">
      <Real unit="m/s" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <!-- 142 -->
    <ScalarVariable name="wheelset[3].right.railIrregularity" valueReference="6104" description="External irregularity r at wheelset 3&apos;s right wheel&apos;s contact, positive = dip [m]" causality="input" variability="continuous">
      <Real unit="m" min="-1" max="1" start="0"/>
    </ScalarVariable>
    <!-- 143 -->
    <ScalarVariable name="wheelset[3].right.contactForce" valueReference="6200" description="Vertical contact force F_c of wheelset 3&apos;s right wheel, compression positive [N]" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 144 -->
    <ScalarVariable name="wheelset[3].right.wheelDisplacement" valueReference="6201" description="Displacement z_w of wheelset 3&apos;s right wheel, downward positive from the unloaded touching position [m]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 145 -->
    <ScalarVariable name="wheelset[3].right.railDisplacement" valueReference="6202" description="Rail displacement under wheelset 3&apos;s right wheel, downward positive [m]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 146 -->
    <ScalarVariable name="wheelset[3].right.contactDeflection" valueReference="6203" description="Hertz deflection delta of wheelset 3&apos;s right wheel, negative while separated [m]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 147 -->
    <ScalarVariable name="wheelset[3].right.wheelVelocity" valueReference="6204" description="Vertical velocity of wheelset 3&apos;s right wheel, downward positive [m/s]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 148 -->
    <ScalarVariable name="wheelset[3].right.suspensionForce" valueReference="6205" description="Force P of static load and primary suspension on wheelset 3&apos;s right wheel&apos;s side of the wheelset, in its spring at +-lateralSemiSpacing, downward positive [N]" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 149 -->
    <ScalarVariable name="wheelset[3].right.irregularity" valueReference="6208" description="Irregularity seen at wheelset 3&apos;s right wheel&apos;s contact now: its flat plus its railIrregularity [m]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 150 -->
    <ScalarVariable name="wheelset[3].right.contactLost" valueReference="6210" description="True while wheelset 3&apos;s right wheel is in the air (contact force zero)" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- 151 -->
    <ScalarVariable name="wheelset[4].left.staticLoad" valueReference="7101" description="Static load Q of wheelset 4&apos;s left wheel on the rail, wheel weight included [N]" causality="input" variability="continuous">
      <Real unit="N" min="0" max="1e7" start="61128.6"/>
    </ScalarVariable>
    <!-- 152 -->
    <ScalarVariable name="wheelset[4].left.bogieDisplacement" valueReference="7102" description="Vertical displacement of the bogie point at wheelset 4&apos;s left wheel&apos;s primary suspension (+-suspension.lateralSemiSpacing), downward positive [m]" causality="input" variability="continuous">
      <Real unit="m" min="-1" max="1" start="0"/>
    </ScalarVariable>
    <!-- 153 -->
    <ScalarVariable name="wheelset[4].left.bogieVelocity" valueReference="7103" description="Vertical velocity of the bogie point at wheelset 4&apos;s left wheel&apos;s primary suspension, downward positive [m/s]" causality="input" variability="continuous">
      <Real unit="m/s" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <!-- 154 -->
    <ScalarVariable name="wheelset[4].left.railIrregularity" valueReference="7104" description="External irregularity r at wheelset 4&apos;s left wheel&apos;s contact, positive = dip [m]" causality="input" variability="continuous">
      <Real unit="m" min="-1" max="1" start="0"/>
    </ScalarVariable>
    <!-- 155 -->
    <ScalarVariable name="wheelset[4].left.contactForce" valueReference="7200" description="Vertical contact force F_c of wheelset 4&apos;s left wheel, compression positive [N]" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 156 -->
    <ScalarVariable name="wheelset[4].left.wheelDisplacement" valueReference="7201" description="Displacement z_w of wheelset 4&apos;s left wheel, downward positive from the unloaded touching position [m]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 157 -->
    <ScalarVariable name="wheelset[4].left.railDisplacement" valueReference="7202" description="Rail displacement under wheelset 4&apos;s left wheel, downward positive [m]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 158 -->
    <ScalarVariable name="wheelset[4].left.contactDeflection" valueReference="7203" description="Hertz deflection delta of wheelset 4&apos;s left wheel, negative while separated [m]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 159 -->
    <ScalarVariable name="wheelset[4].left.wheelVelocity" valueReference="7204" description="Vertical velocity of wheelset 4&apos;s left wheel, downward positive [m/s]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 160 -->
    <ScalarVariable name="wheelset[4].left.suspensionForce" valueReference="7205" description="Force P of static load and primary suspension on wheelset 4&apos;s left wheel&apos;s side of the wheelset, in its spring at +-lateralSemiSpacing, downward positive [N]" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 161 -->
    <ScalarVariable name="wheelset[4].left.irregularity" valueReference="7208" description="Irregularity seen at wheelset 4&apos;s left wheel&apos;s contact now: its flat plus its railIrregularity [m]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 162 -->
    <ScalarVariable name="wheelset[4].left.contactLost" valueReference="7210" description="True while wheelset 4&apos;s left wheel is in the air (contact force zero)" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- 163 -->
    <ScalarVariable name="wheelset[4].right.staticLoad" valueReference="8101" description="Static load Q of wheelset 4&apos;s right wheel on the rail, wheel weight included [N]" causality="input" variability="continuous">
      <Real unit="N" min="0" max="1e7" start="61128.6"/>
    </ScalarVariable>
    <!-- 164 -->
    <ScalarVariable name="wheelset[4].right.bogieDisplacement" valueReference="8102" description="Vertical displacement of the bogie point at wheelset 4&apos;s right wheel&apos;s primary suspension (+-suspension.lateralSemiSpacing), downward positive [m]" causality="input" variability="continuous">
      <Real unit="m" min="-1" max="1" start="0"/>
    </ScalarVariable>
    <!-- 165 -->
    <ScalarVariable name="wheelset[4].right.bogieVelocity" valueReference="8103" description="Vertical velocity of the bogie point at wheelset 4&apos;s right wheel&apos;s primary suspension, downward positive [m/s]" causality="input" variability="continuous">
      <Real unit="m/s" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <!-- 166 -->
    <ScalarVariable name="wheelset[4].right.railIrregularity" valueReference="8104" description="External irregularity r at wheelset 4&apos;s right wheel&apos;s contact, positive = dip [m]" causality="input" variability="continuous">
      <Real unit="m" min="-1" max="1" start="0"/>
    </ScalarVariable>
    <!-- 167 -->
    <ScalarVariable name="wheelset[4].right.contactForce" valueReference="8200" description="Vertical contact force F_c of wheelset 4&apos;s right wheel, compression positive [N]" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 168 -->
    <ScalarVariable name="wheelset[4].right.wheelDisplacement" valueReference="8201" description="Displacement z_w of wheelset 4&apos;s right wheel, downward positive from the unloaded touching position [m]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 169 -->
    <ScalarVariable name="wheelset[4].right.railDisplacement" valueReference="8202" description="Rail displacement under wheelset 4&apos;s right wheel, downward positive [m]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 170 -->
    <ScalarVariable name="wheelset[4].right.contactDeflection" valueReference="8203" description="Hertz deflection delta of wheelset 4&apos;s right wheel, negative while separated [m]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 171 -->
    <ScalarVariable name="wheelset[4].right.wheelVelocity" valueReference="8204" description="Vertical velocity of wheelset 4&apos;s right wheel, downward positive [m/s]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 172 -->
    <ScalarVariable name="wheelset[4].right.suspensionForce" valueReference="8205" description="Force P of static load and primary suspension on wheelset 4&apos;s right wheel&apos;s side of the wheelset, in its spring at +-lateralSemiSpacing, downward positive [N]" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 173 -->
    <ScalarVariable name="wheelset[4].right.irregularity" valueReference="8208" description="Irregularity seen at wheelset 4&apos;s right wheel&apos;s contact now: its flat plus its railIrregularity [m]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 174 -->
    <ScalarVariable name="wheelset[4].right.contactLost" valueReference="8210" description="True while wheelset 4&apos;s right wheel is in the air (contact force zero)" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- 175 -->
    <ScalarVariable name="vehicle.model" valueReference="60" description="Vehicle above the wheelsets: 1 none (the wheelset[i].left/right.bogie* and .staticLoad inputs drive the suspensions), 2 car (the whole coach of vehicle.* on the four wheelsets, bounce, pitch and roll, integrated with the track; the static loads come from its statics and those inputs are ignored)" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="VehicleModel" start="1"/>
    </ScalarVariable>
    <!-- 176 -->
    <ScalarVariable name="vehicle.carBodyMass" valueReference="61" description="Car body mass m_c, the whole car body [kg]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0" start="41762"/>
    </ScalarVariable>
    <!-- 177 -->
    <ScalarVariable name="vehicle.carBodyPitchInertia" valueReference="62" description="Car body pitch moment of inertia about its centre J_c [kg.m2]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" start="2000000"/>
    </ScalarVariable>
    <!-- 178 -->
    <ScalarVariable name="vehicle.carBodyRollInertia" valueReference="72" description="Car body roll moment of inertia about its centre I_c [kg.m2] (SPEC 9: the Manchester benchmark&apos;s, scaled by mass)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" start="74130"/>
    </ScalarVariable>
    <!-- 179 -->
    <ScalarVariable name="vehicle.bogieMass" valueReference="63" description="Bogie frame mass m_b, each bogie [kg]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0" start="2800"/>
    </ScalarVariable>
    <!-- 180 -->
    <ScalarVariable name="vehicle.bogiePitchInertia" valueReference="64" description="Bogie frame pitch moment of inertia about its centre J_b, each bogie [kg.m2]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" start="2800"/>
    </ScalarVariable>
    <!-- 181 -->
    <ScalarVariable name="vehicle.bogieRollInertia" valueReference="73" description="Bogie frame roll moment of inertia about its centre I_b, each bogie [kg.m2]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" start="1844"/>
    </ScalarVariable>
    <!-- 182 -->
    <ScalarVariable name="vehicle.secondaryStiffness" valueReference="65" description="Secondary suspension stiffness k_s at each side of each bogie, between the bogie frame and the car body [N/m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="0" start="410000"/>
    </ScalarVariable>
    <!-- 183 -->
    <ScalarVariable name="vehicle.secondaryDamping" valueReference="66" description="Secondary suspension damping c_s at each side of each bogie [N.s/m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0" start="26000"/>
    </ScalarVariable>
    <!-- 184 -->
    <ScalarVariable name="vehicle.secondaryLateralSemiSpacing" valueReference="74" description="Lateral semi-spacing s of the secondary suspensions, at +s (left) and -s (right) of the centre line [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" start="1"/>
    </ScalarVariable>
    <!-- 185 -->
    <ScalarVariable name="vehicle.bogieSpacing" valueReference="67" description="Distance L between the bogie centres [m]; the wheelsets sit 0, b, L, L + b behind wheelset 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" start="19"/>
    </ScalarVariable>
    <!-- 186 -->
    <ScalarVariable name="vehicle.wheelbase" valueReference="68" description="Bogie wheelbase b, distance between a bogie&apos;s two wheelsets [m]; less than vehicle.bogieSpacing" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" start="2.5"/>
    </ScalarVariable>
    <!-- 187 -->
    <ScalarVariable name="vehicle.gravity" valueReference="69" description="Gravitational acceleration g [m/s2]: the static wheel loads are g (wheelset.mass/2 + m_b/4 + m_c/8) for the symmetric coach" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" min="0" start="9.81"/>
    </ScalarVariable>
    <!-- 188 -->
    <ScalarVariable name="carBody.displacement" valueReference="220" description="Car body centre displacement from static equilibrium, downward positive [m] (0 without the coach)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 189 -->
    <ScalarVariable name="carBody.acceleration" valueReference="221" description="Car body centre vertical acceleration, downward positive [m/s2] (0 without the coach)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- 190 -->
    <ScalarVariable name="carBody.pitch" valueReference="222" description="Car body pitch from static equilibrium, positive when the rear goes down [rad] (0 without the coach)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 191 -->
    <ScalarVariable name="bogie[1].displacement" valueReference="230" description="Bounce of bogie 1&apos;s frame centre (wheelsets 1 and 2) from static equilibrium, downward positive [m] (0 without the coach)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 192 -->
    <ScalarVariable name="bogie[1].pitch" valueReference="231" description="Pitch of bogie 1&apos;s frame, positive when the rear goes down [rad] (0 without the coach)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 193 -->
    <ScalarVariable name="bogie[2].displacement" valueReference="232" description="Bounce of bogie 2&apos;s frame centre (wheelsets 3 and 4) from static equilibrium, downward positive [m] (0 without the coach)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 194 -->
    <ScalarVariable name="bogie[2].pitch" valueReference="233" description="Pitch of bogie 2&apos;s frame, positive when the rear goes down [rad] (0 without the coach)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 195 -->
    <ScalarVariable name="carBody.roll" valueReference="223" description="Car body roll from static equilibrium, positive when the left side goes down [rad] (0 without the coach)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 196 -->
    <ScalarVariable name="carBody.rollAcceleration" valueReference="225" description="Car body roll acceleration [rad/s2] (0 without the coach)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <!-- 197 -->
    <ScalarVariable name="bogie[1].roll" valueReference="234" description="Roll of bogie 1&apos;s frame, positive when the left side goes down [rad] (0 without the coach)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 198 -->
    <ScalarVariable name="bogie[2].roll" valueReference="235" description="Roll of bogie 2&apos;s frame, positive when the left side goes down [rad] (0 without the coach)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="47" dependencies=""/>
      <Unknown index="48" dependencies=""/>
      <Unknown index="62" dependencies=""/>
      <Unknown index="63" dependencies=""/>
      <Unknown index="67" dependencies=""/>
      <Unknown index="68" dependencies=""/>
      <Unknown index="72" dependencies=""/>
      <Unknown index="73" dependencies=""/>
      <Unknown index="77" dependencies=""/>
      <Unknown index="78" dependencies=""/>
      <Unknown index="83" dependencies=""/>
      <Unknown index="84" dependencies=""/>
      <Unknown index="85" dependencies=""/>
      <Unknown index="86" dependencies=""/>
      <Unknown index="87" dependencies=""/>
      <Unknown index="88" dependencies="79 80 81 91 103 115 127 139 151 163" dependenciesKind="dependent fixed fixed dependent fixed fixed fixed fixed fixed fixed"/>
      <Unknown index="89" dependencies=""/>
      <Unknown index="90" dependencies=""/>
      <Unknown index="95" dependencies=""/>
      <Unknown index="96" dependencies=""/>
      <Unknown index="97" dependencies=""/>
      <Unknown index="98" dependencies=""/>
      <Unknown index="99" dependencies=""/>
      <Unknown index="100" dependencies="79 91 92 93 103 115 127 139 151 163" dependenciesKind="dependent dependent fixed fixed fixed fixed fixed fixed fixed fixed"/>
      <Unknown index="101" dependencies=""/>
      <Unknown index="102" dependencies=""/>
      <Unknown index="107" dependencies=""/>
      <Unknown index="108" dependencies=""/>
      <Unknown index="109" dependencies=""/>
      <Unknown index="110" dependencies=""/>
      <Unknown index="111" dependencies=""/>
      <Unknown index="112" dependencies="79 91 103 104 105 115 127 139 151 163" dependenciesKind="fixed fixed dependent fixed fixed dependent fixed fixed fixed fixed"/>
      <Unknown index="113" dependencies=""/>
      <Unknown index="114" dependencies=""/>
      <Unknown index="119" dependencies=""/>
      <Unknown index="120" dependencies=""/>
      <Unknown index="121" dependencies=""/>
      <Unknown index="122" dependencies=""/>
      <Unknown index="123" dependencies=""/>
      <Unknown index="124" dependencies="79 91 103 115 116 117 127 139 151 163" dependenciesKind="fixed fixed dependent dependent fixed fixed fixed fixed fixed fixed"/>
      <Unknown index="125" dependencies=""/>
      <Unknown index="126" dependencies=""/>
      <Unknown index="131" dependencies=""/>
      <Unknown index="132" dependencies=""/>
      <Unknown index="133" dependencies=""/>
      <Unknown index="134" dependencies=""/>
      <Unknown index="135" dependencies=""/>
      <Unknown index="136" dependencies="79 91 103 115 127 128 129 139 151 163" dependenciesKind="fixed fixed fixed fixed dependent fixed fixed dependent fixed fixed"/>
      <Unknown index="137" dependencies=""/>
      <Unknown index="138" dependencies=""/>
      <Unknown index="143" dependencies=""/>
      <Unknown index="144" dependencies=""/>
      <Unknown index="145" dependencies=""/>
      <Unknown index="146" dependencies=""/>
      <Unknown index="147" dependencies=""/>
      <Unknown index="148" dependencies="79 91 103 115 127 139 140 141 151 163" dependenciesKind="fixed fixed fixed fixed dependent dependent fixed fixed fixed fixed"/>
      <Unknown index="149" dependencies=""/>
      <Unknown index="150" dependencies=""/>
      <Unknown index="155" dependencies=""/>
      <Unknown index="156" dependencies=""/>
      <Unknown index="157" dependencies=""/>
      <Unknown index="158" dependencies=""/>
      <Unknown index="159" dependencies=""/>
      <Unknown index="160" dependencies="79 91 103 115 127 139 151 152 153 163" dependenciesKind="fixed fixed fixed fixed fixed fixed dependent fixed fixed dependent"/>
      <Unknown index="161" dependencies=""/>
      <Unknown index="162" dependencies=""/>
      <Unknown index="167" dependencies=""/>
      <Unknown index="168" dependencies=""/>
      <Unknown index="169" dependencies=""/>
      <Unknown index="170" dependencies=""/>
      <Unknown index="171" dependencies=""/>
      <Unknown index="172" dependencies="79 91 103 115 127 139 151 163 164 165" dependenciesKind="fixed fixed fixed fixed fixed fixed dependent dependent fixed fixed"/>
      <Unknown index="173" dependencies=""/>
      <Unknown index="174" dependencies=""/>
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
    </Outputs>
    <InitialUnknowns>
      <Unknown index="47"/>
      <Unknown index="48"/>
      <Unknown index="62"/>
      <Unknown index="63"/>
      <Unknown index="67"/>
      <Unknown index="68"/>
      <Unknown index="72"/>
      <Unknown index="73"/>
      <Unknown index="77"/>
      <Unknown index="78"/>
      <Unknown index="83"/>
      <Unknown index="84"/>
      <Unknown index="85"/>
      <Unknown index="86"/>
      <Unknown index="87"/>
      <Unknown index="88"/>
      <Unknown index="89"/>
      <Unknown index="90"/>
      <Unknown index="95"/>
      <Unknown index="96"/>
      <Unknown index="97"/>
      <Unknown index="98"/>
      <Unknown index="99"/>
      <Unknown index="100"/>
      <Unknown index="101"/>
      <Unknown index="102"/>
      <Unknown index="107"/>
      <Unknown index="108"/>
      <Unknown index="109"/>
      <Unknown index="110"/>
      <Unknown index="111"/>
      <Unknown index="112"/>
      <Unknown index="113"/>
      <Unknown index="114"/>
      <Unknown index="119"/>
      <Unknown index="120"/>
      <Unknown index="121"/>
      <Unknown index="122"/>
      <Unknown index="123"/>
      <Unknown index="124"/>
      <Unknown index="125"/>
      <Unknown index="126"/>
      <Unknown index="131"/>
      <Unknown index="132"/>
      <Unknown index="133"/>
      <Unknown index="134"/>
      <Unknown index="135"/>
      <Unknown index="136"/>
      <Unknown index="137"/>
      <Unknown index="138"/>
      <Unknown index="143"/>
      <Unknown index="144"/>
      <Unknown index="145"/>
      <Unknown index="146"/>
      <Unknown index="147"/>
      <Unknown index="148"/>
      <Unknown index="149"/>
      <Unknown index="150"/>
      <Unknown index="155"/>
      <Unknown index="156"/>
      <Unknown index="157"/>
      <Unknown index="158"/>
      <Unknown index="159"/>
      <Unknown index="160"/>
      <Unknown index="161"/>
      <Unknown index="162"/>
      <Unknown index="167"/>
      <Unknown index="168"/>
      <Unknown index="169"/>
      <Unknown index="170"/>
      <Unknown index="171"/>
      <Unknown index="172"/>
      <Unknown index="173"/>
      <Unknown index="174"/>
      <Unknown index="188"/>
      <Unknown index="189"/>
      <Unknown index="190"/>
      <Unknown index="191"/>
      <Unknown index="192"/>
      <Unknown index="193"/>
      <Unknown index="194"/>
      <Unknown index="195"/>
      <Unknown index="196"/>
      <Unknown index="197"/>
      <Unknown index="198"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
