<?xml version="1.0" encoding="UTF-8"?>
<!-- Generated from the variables table src/fmus/wheelrail.rs by fmu-build; do not edit. -->
<fmiModelDescription
  fmiVersion="2.0"
  modelName="WheelRail"
  guid="{20d01c52-dcc8-4d13-f07c-a97fb59da0f3}"
  description="Vertical wheel-rail contact force under a wheel flat: wheel on its primary suspension, Hertz contact, UIC 54 rail as beam elements on discrete pad-block-ballast supports, Newmark time stepping"
  version="0.1.0"
  license="MIT OR Apache-2.0"
  generationTool="wheelrail fmu-build 0.1.0"
  variableNamingConvention="structured">
  <CoSimulation modelIdentifier="WheelRail" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="true" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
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
  </TypeDefinitions>
  <LogCategories>
    <Category name="logStatusError" description="Calls that return fmi2Error or fmi2Fatal, with the reason (always logged)"/>
    <Category name="logStatusWarning" description="Calls that return fmi2Warning"/>
    <Category name="logCalls" description="Every fmi2 call, with its arguments"/>
    <Category name="logEvents" description="State-machine transitions, loss and recovery of wheel-rail contact"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="0.02" stepSize="0.0001"/>
  <ModelVariables>
    <!-- 1 -->
    <ScalarVariable name="wheel.mass" valueReference="1" description="Unsprung wheel mass m_w [kg]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0" start="311"/>
    </ScalarVariable>
    <!-- 2 -->
    <ScalarVariable name="wheel.radius" valueReference="2" description="Wheel rolling radius R_w [m]; sets the flat&apos;s recurrence 2 pi R_w. Changing it does not change contact.hertzConstant" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" start="0.39"/>
    </ScalarVariable>
    <!-- 3 -->
    <ScalarVariable name="suspension.stiffness" valueReference="3" description="Primary suspension stiffness k_r [N/m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="0" start="2210000"/>
    </ScalarVariable>
    <!-- 4 -->
    <ScalarVariable name="suspension.damping" valueReference="4" description="Primary suspension damping c_r [N.s/m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0" start="165960"/>
    </ScalarVariable>
    <!-- 5 -->
    <ScalarVariable name="rail.massPerLength" valueReference="5" description="Rail mass per length m (UIC 54) [kg/m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg/m" min="0" start="54.4"/>
    </ScalarVariable>
    <!-- 6 -->
    <ScalarVariable name="rail.youngsModulus" valueReference="6" description="Rail Young&apos;s modulus E [Pa]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" min="0" start="2.1e11"/>
    </ScalarVariable>
    <!-- 7 -->
    <ScalarVariable name="rail.poissonRatio" valueReference="7" description="Rail Poisson&apos;s ratio nu [1] (Timoshenko shear modulus G = E/(2(1+nu)))" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1" max="0.5" start="0.3"/>
    </ScalarVariable>
    <!-- 8 -->
    <ScalarVariable name="rail.secondMomentOfArea" valueReference="8" description="Rail second moment of area, vertical bending, I [m4]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m4" min="0" start="2.346e-5"/>
    </ScalarVariable>
    <!-- 9 -->
    <ScalarVariable name="pad.stiffness" valueReference="9" description="Rail pad stiffness k_p [N/m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="0" start="1.152e8"/>
    </ScalarVariable>
    <!-- 10 -->
    <ScalarVariable name="pad.damping" valueReference="10" description="Rail pad damping c_p [N.s/m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0" start="9000"/>
    </ScalarVariable>
    <!-- 11 -->
    <ScalarVariable name="block.mass" valueReference="11" description="Concrete block mass m_b (one block of the bi-block sleeper) [kg]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0" start="94.8"/>
    </ScalarVariable>
    <!-- 12 -->
    <ScalarVariable name="ballast.stiffness" valueReference="12" description="Under-block layer stiffness k_b per rail seat [N/m] (slab track: the bearing under the slab)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="0" start="1.758e7"/>
    </ScalarVariable>
    <!-- 13 -->
    <ScalarVariable name="ballast.damping" valueReference="13" description="Under-block layer damping c_b per rail seat [N.s/m] (slab track: the bearing under the slab)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0" start="8000"/>
    </ScalarVariable>
    <!-- 14 -->
    <ScalarVariable name="ballast.mass" valueReference="39" description="Ballast mass under each rail seat m_bl [kg], on the subgrade (0 = no such layer: the ballast layer stands on the ground)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0" start="0"/>
    </ScalarVariable>
    <!-- 15 -->
    <ScalarVariable name="ballast.shearStiffness" valueReference="40" description="Shear stiffness k_w between neighbouring ballast masses [N/m] (with ballast.mass &gt; 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="0" start="0"/>
    </ScalarVariable>
    <!-- 16 -->
    <ScalarVariable name="ballast.shearDamping" valueReference="41" description="Shear damping c_w between neighbouring ballast masses [N.s/m] (with ballast.mass &gt; 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0" start="0"/>
    </ScalarVariable>
    <!-- 17 -->
    <ScalarVariable name="subgrade.stiffness" valueReference="42" description="Subgrade stiffness k_f under each ballast mass [N/m] (&gt; 0 with ballast.mass &gt; 0; unused without)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="0" start="0"/>
    </ScalarVariable>
    <!-- 18 -->
    <ScalarVariable name="subgrade.damping" valueReference="43" description="Subgrade damping c_f under each ballast mass [N.s/m] (with ballast.mass &gt; 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0" start="0"/>
    </ScalarVariable>
    <!-- 19 -->
    <ScalarVariable name="track.support" valueReference="44" description="What the rail pads sit on: 1 a block per rail seat, 2 a slab (a beam under the rail on a bearing per rail seat)" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="TrackSupport" start="1"/>
    </ScalarVariable>
    <!-- 20 -->
    <ScalarVariable name="slab.massPerLength" valueReference="45" description="Slab mass per length under one rail m&apos;_s [kg/m] (track.support = slab)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg/m" min="0" start="1050"/>
    </ScalarVariable>
    <!-- 21 -->
    <ScalarVariable name="slab.bendingStiffness" valueReference="46" description="Slab bending stiffness under one rail E_s I_s [N.m2] (track.support = slab)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m2" min="0" start="1.071e8"/>
    </ScalarVariable>
    <!-- 22 -->
    <ScalarVariable name="slab.length" valueReference="47" description="Length of one slab [m], a whole number of bays, free joints at bay boundaries (0 = continuous; moving contacts need 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" start="0"/>
    </ScalarVariable>
    <!-- 23 -->
    <ScalarVariable name="track.supportSpacing" valueReference="14" description="Support (sleeper) spacing a [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.05" max="5" start="0.6"/>
    </ScalarVariable>
    <!-- 24 -->
    <ScalarVariable name="track.supportCount" valueReference="15" description="Number of supports N of the track proper, where the wheel runs; track.absorbingBays more are added beyond each end, and the rail is (N + 2 absorbingBays) a long with half a bay beyond each end support [1]" causality="parameter" variability="fixed" initial="exact">
      <Integer min="4" max="2000" start="16"/>
    </ScalarVariable>
    <!-- 25 -->
    <ScalarVariable name="track.elementsPerBay" valueReference="16" description="Rail beam elements per bay; even, so each support sits on a node [1]" causality="parameter" variability="fixed" initial="exact">
      <Integer min="2" max="64" start="4"/>
    </ScalarVariable>
    <!-- 26 -->
    <ScalarVariable name="track.absorbingBays" valueReference="32" description="Absorbing supports added beyond each end, with damping ramping up so waves leaving the track do not come back to the wheel; 0 = plain free ends [1]" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="200" start="12"/>
    </ScalarVariable>
    <!-- 27 -->
    <ScalarVariable name="contact.hertzConstant" valueReference="17" description="Hertz constant k_H in F = k_H delta^1.5 [N/m1.5]; default from Hertz theory for R_w = 0.39 m on a 0.30 m rail head, not recomputed when wheel.radius changes" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m1.5" min="0" max="1e14" start="9e10"/>
    </ScalarVariable>
    <!-- 28 -->
    <ScalarVariable name="contact.position" valueReference="18" description="Contact point in the central bay as a fraction of the bay from its support: 0 above a support, 0.5 mid-span [1]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" max="1" start="0.5"/>
    </ScalarVariable>
    <!-- 29 -->
    <ScalarVariable name="flat.depth" valueReference="19" description="Rounded flat depth d [m] (0 = no flat; unused for the new flat, whose depth follows from its length)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" start="2e-4"/>
    </ScalarVariable>
    <!-- 30 -->
    <ScalarVariable name="flat.length" valueReference="20" description="Flat length l along the tread [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" start="0.025"/>
    </ScalarVariable>
    <!-- 31 -->
    <ScalarVariable name="flat.startDistance" valueReference="21" description="Rolled distance s0 at which the flat&apos;s leading edge first reaches the contact [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" start="0.1"/>
    </ScalarVariable>
    <!-- 32 -->
    <ScalarVariable name="solver.timeStep" valueReference="22" description="Largest internal Newmark time step dt [s]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="1e-8" max="0.01" start="1e-4"/>
    </ScalarVariable>
    <!-- 33 -->
    <ScalarVariable name="solver.newmarkGamma" valueReference="23" description="Newmark gamma [1] (1/2: no numerical damping)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.5" max="1" start="0.5"/>
    </ScalarVariable>
    <!-- 34 -->
    <ScalarVariable name="solver.newmarkBeta" valueReference="24" description="Newmark beta [1] (1/4 with gamma 1/2: average acceleration)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.25" max="0.5" start="0.25"/>
    </ScalarVariable>
    <!-- 35 -->
    <ScalarVariable name="rail.density" valueReference="25" description="Rail steel density [kg/m3] (Timoshenko shear area A = massPerLength / density)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg/m3" min="0" start="7850"/>
    </ScalarVariable>
    <!-- 36 -->
    <ScalarVariable name="rail.shearFactor" valueReference="26" description="Timoshenko shear factor kappa [1]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" max="1" start="0.4"/>
    </ScalarVariable>
    <!-- 37 -->
    <ScalarVariable name="rail.beam" valueReference="27" description="Rail beam theory: 1 Euler-Bernoulli, 2 Timoshenko" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="BeamTheory" start="1"/>
    </ScalarVariable>
    <!-- 38 -->
    <ScalarVariable name="track.model" valueReference="28" description="Track model: 1 discrete FE, 2 continuous analytical" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="TrackModel" start="1"/>
    </ScalarVariable>
    <!-- 39 -->
    <ScalarVariable name="contact.moving" valueReference="29" description="Whether the contact point travels along the rail at the wheel&apos;s speed (endless track)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- 40 -->
    <ScalarVariable name="flat.shape" valueReference="30" description="Flat shape: 1 rounded, 2 new (chord; flat.depth unused)" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="FlatShape" start="1"/>
    </ScalarVariable>
    <!-- 41 -->
    <ScalarVariable name="flat.input" valueReference="31" description="How the flat enters the contact: 1 profile, 2 wheel-centre trajectory" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="FlatInput" start="1"/>
    </ScalarVariable>
    <!-- 42 -->
    <ScalarVariable name="irregularity.spectrum" valueReference="33" description="Spectrum of the random vertical track irregularity, one-sided in m2/(rad/m): 1 none, 2 German low interference, 3 German high interference, 4 US FRA class irregularity.fraClass" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="IrregularitySpectrum" start="1"/>
    </ScalarVariable>
    <!-- 43 -->
    <ScalarVariable name="irregularity.fraClass" valueReference="34" description="US FRA track class of the irregularity spectrum, 1 (worst) to 6 (best) [1]; used when irregularity.spectrum = fra" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="6" start="6"/>
    </ScalarVariable>
    <!-- 44 -->
    <ScalarVariable name="irregularity.seed" valueReference="35" description="Seed of the irregularity&apos;s random phases, any Integer [1]; the same seed gives the same rail bit for bit" causality="parameter" variability="fixed" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <!-- 45 -->
    <ScalarVariable name="irregularity.minWavelength" valueReference="36" description="Shortest wavelength of the track irregularity lambda_min [m]; below irregularity.maxWavelength" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" start="1"/>
    </ScalarVariable>
    <!-- 46 -->
    <ScalarVariable name="irregularity.maxWavelength" valueReference="37" description="Longest wavelength of the track irregularity lambda_max [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" start="120"/>
    </ScalarVariable>
    <!-- 47 -->
    <ScalarVariable name="irregularity.scale" valueReference="38" description="Factor on the track irregularity&apos;s amplitude [1] (variance times its square; 0 = none)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" start="1"/>
    </ScalarVariable>
    <!-- 48 -->
    <ScalarVariable name="speed" valueReference="100" description="Train speed v [m/s]" causality="input" variability="continuous">
      <Real unit="m/s" min="0" max="150" start="18"/>
    </ScalarVariable>
    <!-- 49 -->
    <ScalarVariable name="staticLoad" valueReference="101" description="Static wheel load Q on the rail, wheel weight included [N]" causality="input" variability="continuous">
      <Real unit="N" min="0" max="1e7" start="61128.6"/>
    </ScalarVariable>
    <!-- 50 -->
    <ScalarVariable name="bogieDisplacement" valueReference="102" description="Bogie vertical displacement z_b, downward positive [m]" causality="input" variability="continuous">
      <Real unit="m" min="-1" max="1" start="0"/>
    </ScalarVariable>
    <!-- 51 -->
    <ScalarVariable name="bogieVelocity" valueReference="103" description="Bogie vertical velocity, downward positive [m/s]" causality="input" variability="continuous">
      <Real unit="m/s" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <!-- 52 -->
    <ScalarVariable name="railIrregularity" valueReference="104" description="External irregularity r at the contact, positive = dip [m]" causality="input" variability="continuous">
      <Real unit="m" min="-1" max="1" start="0"/>
    </ScalarVariable>
    <!-- 53 -->
    <ScalarVariable name="contactForce" valueReference="200" description="Vertical wheel-rail contact force F_c, compression positive [N]" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 54 -->
    <ScalarVariable name="wheelDisplacement" valueReference="201" description="Wheel displacement z_w, downward positive from the unloaded touching position [m]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 55 -->
    <ScalarVariable name="railDisplacement" valueReference="202" description="Rail displacement under the wheel, downward positive [m]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 56 -->
    <ScalarVariable name="contactDeflection" valueReference="203" description="Hertz deflection delta, negative while separated [m]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 57 -->
    <ScalarVariable name="wheelVelocity" valueReference="204" description="Wheel vertical velocity, downward positive [m/s]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 58 -->
    <ScalarVariable name="suspensionForce" valueReference="205" description="Force P of static load and primary suspension on the wheel, downward positive [N]" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 59 -->
    <ScalarVariable name="blockDisplacement" valueReference="206" description="Displacement of the block nearest the contact, downward positive [m]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 60 -->
    <ScalarVariable name="ballastForce" valueReference="207" description="Force from the block nearest the contact into the ground, compression positive [N]" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 61 -->
    <ScalarVariable name="irregularity" valueReference="208" description="Irregularity seen at the contact now, flat plus railIrregularity [m]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 62 -->
    <ScalarVariable name="distance" valueReference="209" description="Rolled distance s [m]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 63 -->
    <ScalarVariable name="contactLost" valueReference="210" description="True while the wheel is in the air (contact force zero)" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- 64 -->
    <ScalarVariable name="groundForce" valueReference="211" description="Total force the track passes into the ground: every rail seat&apos;s lowest layer, compression positive [N]" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="53" dependencies=""/>
      <Unknown index="54" dependencies=""/>
      <Unknown index="55" dependencies=""/>
      <Unknown index="56" dependencies=""/>
      <Unknown index="57" dependencies=""/>
      <Unknown index="58" dependencies="49 50 51" dependenciesKind="dependent fixed fixed"/>
      <Unknown index="59" dependencies=""/>
      <Unknown index="60" dependencies=""/>
      <Unknown index="61" dependencies=""/>
      <Unknown index="62" dependencies=""/>
      <Unknown index="63" dependencies=""/>
      <Unknown index="64" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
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
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
