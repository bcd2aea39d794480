<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription
  fmiVersion="2.0"
  modelName="AxleBoxBearing"
  guid="{4443b86b-cafa-930a-7111-a4866e8d3d79}"
  description="Gupta-type dynamic model of a high-speed-train axle-box cylindrical roller bearing (rollers, rings, housing support, Hertzian wheel-rail contact). Frame: X shaft axis, Y horizontal, Z vertical up; azimuth from +Y towards +Z; load zone at the top."
  version="0.1.0"
  generationTool="AxleBoxBearing (hand-maintained XML; build.rs generates the Rust binding)"
  generationDateAndTime="2026-12-13T17:00:00Z"
  variableNamingConvention="structured"
  numberOfEventIndicators="0">

  <CoSimulation
    modelIdentifier="AxleBoxBearing"
    canHandleVariableCommunicationStepSize="true"
    canInterpolateInputs="true"
    maxOutputDerivativeOrder="0"
    canGetAndSetFMUstate="true"
    canSerializeFMUstate="true"
    providesDirectionalDerivative="false"
    canNotUseMemoryManagementFunctions="true"/>

  <UnitDefinitions>
    <!-- FMI 2.0 section 2.2.2: value_displayUnit = factor * value_unit + offset
         (so deg = 57.29... * rad, rpm = 9.549... * rad/s, g = 0.10197... * m/s2). -->
    <Unit name="m">
      <BaseUnit m="1"/>
      <DisplayUnit name="mm" factor="1000"/>
      <DisplayUnit name="um" factor="1000000"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
      <DisplayUnit name="km/h" factor="3.6"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
      <DisplayUnit name="g" factor="0.10197162129779283"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
      <DisplayUnit name="deg" factor="57.29577951308232"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit rad="1" s="-1"/>
      <DisplayUnit name="rpm" factor="9.549296585513721"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
      <DisplayUnit name="kN" factor="0.001"/>
    </Unit>
    <Unit name="N/m">
      <BaseUnit kg="1" s="-2"/>
    </Unit>
    <Unit name="N.s/m">
      <BaseUnit kg="1" s="-1"/>
    </Unit>
    <Unit name="kg/m">
      <BaseUnit kg="1" m="-1"/>
    </Unit>
    <Unit name="N.m2">
      <BaseUnit kg="1" m="3" s="-2"/>
    </Unit>
    <Unit name="kg">
      <BaseUnit kg="1"/>
    </Unit>
    <Unit name="Pa">
      <BaseUnit kg="1" m="-1" s="-2"/>
      <DisplayUnit name="GPa" factor="1e-09"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
      <DisplayUnit name="us" factor="1000000"/>
    </Unit>
    <Unit name="Hz">
      <BaseUnit s="-1"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="W">
      <BaseUnit kg="1" m="2" s="-3"/>
    </Unit>
    <Unit name="m2/s">
      <BaseUnit m="2" s="-1"/>
      <DisplayUnit name="mm2/s" factor="1000000"/>
    </Unit>
    <!-- N/m10/9: the exponents are not integers, so no BaseUnit can be declared -->
    <Unit name="N/m10/9"/>
    <!-- m/N2/3: the exponents are not integers, so no BaseUnit can be declared -->
    <Unit name="m/N2/3"/>
  </UnitDefinitions>

  <TypeDefinitions>
    <SimpleType name="Length">
      <Real quantity="Length" unit="m" displayUnit="mm"/>
    </SimpleType>
    <SimpleType name="Distance">
      <Real quantity="Length" unit="m"/>
    </SimpleType>
    <SimpleType name="Velocity">
      <Real quantity="Velocity" unit="m/s"/>
    </SimpleType>
    <SimpleType name="Acceleration">
      <Real quantity="Acceleration" unit="m/s2" displayUnit="g"/>
    </SimpleType>
    <SimpleType name="Angle">
      <Real quantity="Angle" unit="rad" displayUnit="deg"/>
    </SimpleType>
    <SimpleType name="AngularVelocity">
      <Real quantity="AngularVelocity" unit="rad/s" displayUnit="rpm"/>
    </SimpleType>
    <SimpleType name="Force">
      <Real quantity="Force" unit="N" displayUnit="kN"/>
    </SimpleType>
    <SimpleType name="Stiffness">
      <Real quantity="TranslationalSpringConstant" unit="N/m"/>
    </SimpleType>
    <SimpleType name="Damping">
      <Real quantity="TranslationalDampingConstant" unit="N.s/m"/>
    </SimpleType>
    <SimpleType name="Mass">
      <Real quantity="Mass" unit="kg"/>
    </SimpleType>
    <SimpleType name="Modulus">
      <Real quantity="ModulusOfElasticity" unit="Pa" displayUnit="GPa"/>
    </SimpleType>
    <SimpleType name="Time">
      <Real quantity="Time" unit="s" displayUnit="us"/>
    </SimpleType>
    <SimpleType name="Frequency">
      <Real quantity="Frequency" unit="Hz"/>
    </SimpleType>
    <SimpleType name="Torque">
      <Real quantity="Torque" unit="N.m"/>
    </SimpleType>
    <SimpleType name="Power">
      <Real quantity="Power" unit="W"/>
    </SimpleType>
    <SimpleType name="KinematicViscosity">
      <Real quantity="KinematicViscosity" unit="m2/s" displayUnit="mm2/s"/>
    </SimpleType>
    <SimpleType name="ContactStiffness">
      <Real quantity="HertzLineContactStiffness" unit="N/m10/9"/>
    </SimpleType>
    <SimpleType name="WheelRailConstant">
      <Real quantity="HertzWheelRailConstant" unit="m/N2/3"/>
    </SimpleType>
    <SimpleType name="TrackSource">
      <Enumeration quantity="TrackSource">
        <Item name="none" value="1" description="Smooth track: TI = 0"/>
        <Item name="germanLowDisturbance" value="2" description="Generated from the German high-speed low-disturbance spectrum (A_v = 4.032e-7 m rad)"/>
        <Item name="germanHighDisturbance" value="3" description="Generated from the German high-speed high-disturbance spectrum (A_v = 1.080e-6 m rad)"/>
        <Item name="external" value="4" description="Read from the input trackIrregularity"/>
        <Item name="file" value="5" description="Measured: read from the text/CSV file track.file (distance, irregularity), interpolated at the distance travelled"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="WheelRailMode">
      <Enumeration quantity="WheelRailMode">
        <Item name="hertz" value="1" description="Hertz contact of Eq. 13 with the track irregularity"/>
        <Item name="external" value="2" description="The input wheelRailForce.input (a vehicle-track model computes the contact)"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="TrackStructure">
      <Enumeration quantity="TrackStructure">
        <Item name="rigid" value="1" description="The paper's rigid rail under the wheel-rail Hertz spring (Eq. 13)"/>
        <Item name="flexible" value="2" description="A lumped rail-pad-sleeper-foundation track under the moving wheel, stiffer over the sleepers than between them (parameters track.*; defaults: a ballasted line)"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="WheelFlatShape">
      <Enumeration quantity="WheelFlatShape">
        <Item name="fresh" value="1" description="A fresh flat: a chord of the wheel's circle with sharp edges, over which the wheel pivots"/>
        <Item name="rounded" value="2" description="A worn flat: the haversine of Newton and Clark, depth L^2/(16 R)"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="ContactDampingModel">
      <Enumeration quantity="ContactDampingModel">
        <Item name="constant" value="1" description="The paper's constant contactDamping c_rr (Eq. 4)"/>
        <Item name="dampingRatio" value="2" description="c = 2 zeta sqrt(k_lin(delta) m_eff) with zeta = contactDampingRatio: each contact rings down like a lubricated contact"/>
      </Enumeration>
    </SimpleType>
  </TypeDefinitions>

  <LogCategories>
    <Category name="logEvents" description="Lifecycle calls and events (initialization, reset, terminate, state get/set)"/>
    <Category name="logStatusWarning" description="Calls returning fmi2Warning"/>
    <Category name="logStatusDiscard" description="Calls returning fmi2Discard (e.g. a diverged step)"/>
    <Category name="logStatusError" description="Calls returning fmi2Error (illegal calls, refused values)"/>
    <Category name="logStatusFatal" description="Calls returning fmi2Fatal"/>
    <Category name="logAll" description="Everything"/>
  </LogCategories>

  <DefaultExperiment startTime="0" stopTime="0.2" stepSize="1e-4"/>

  <ModelVariables>
    <!-- 1 -->
    <ScalarVariable name="rollerCount" valueReference="1" causality="parameter" variability="fixed" initial="exact" description="Number of rollers N_b; must fit on the pitch circle">
      <Integer min="3" max="40" start="17"/>
      <Annotations><Tool name="AxleBoxBearing"><Field type="usize"/></Tool></Annotations>
    </ScalarVariable>
    <!-- 2 -->
    <ScalarVariable name="rollerDiameter" valueReference="2" causality="parameter" variability="fixed" initial="exact" description="Roller diameter d_b">
      <Real declaredType="Length" min="0" start="0.026"/>
      <Annotations><Tool name="AxleBoxBearing"><Field minExclusive="true"/></Tool></Annotations>
    </ScalarVariable>
    <!-- 3 -->
    <ScalarVariable name="rollerLength" valueReference="3" causality="parameter" variability="fixed" initial="exact" description="Roller effective contact length l">
      <Real declaredType="Length" min="0" start="0.050"/>
      <Annotations><Tool name="AxleBoxBearing"><Field minExclusive="true"/></Tool></Annotations>
    </ScalarVariable>
    <!-- 4 -->
    <ScalarVariable name="innerRacewayDiameter" valueReference="4" causality="parameter" variability="fixed" initial="exact" description="Inner raceway diameter d_ri">
      <Real declaredType="Length" min="0" start="0.164"/>
      <Annotations><Tool name="AxleBoxBearing"><Field minExclusive="true"/></Tool></Annotations>
    </ScalarVariable>
    <!-- 5 -->
    <ScalarVariable name="outerRacewayDiameter" valueReference="5" causality="parameter" variability="fixed" initial="exact" description="Outer raceway diameter d_ro">
      <Real declaredType="Length" min="0" start="0.216"/>
      <Annotations><Tool name="AxleBoxBearing"><Field minExclusive="true"/></Tool></Annotations>
    </ScalarVariable>
    <!-- 6 -->
    <ScalarVariable name="rollerMass" valueReference="6" causality="parameter" variability="fixed" initial="exact" description="Mass of one roller m_b">
      <Real declaredType="Mass" min="0" start="0.2"/>
      <Annotations><Tool name="AxleBoxBearing"><Field minExclusive="true"/></Tool></Annotations>
    </ScalarVariable>
    <!-- 7 -->
    <ScalarVariable name="innerRingMass" valueReference="7" causality="parameter" variability="fixed" initial="exact" description="Mass of inner ring plus half wheelset m_r">
      <Real declaredType="Mass" min="0" start="851"/>
      <Annotations><Tool name="AxleBoxBearing"><Field minExclusive="true"/></Tool></Annotations>
    </ScalarVariable>
    <!-- 8 -->
    <ScalarVariable name="outerRingMass" valueReference="8" causality="parameter" variability="fixed" initial="exact" description="Mass of outer ring plus housing (axle box) m_o">
      <Real declaredType="Mass" min="0" start="35"/>
      <Annotations><Tool name="AxleBoxBearing"><Field minExclusive="true"/></Tool></Annotations>
    </ScalarVariable>
    <!-- 9 -->
    <ScalarVariable name="youngsModulus" valueReference="9" causality="parameter" variability="fixed" initial="exact" description="Young's modulus E of rollers and rings">
      <Real declaredType="Modulus" min="0" start="2.0e11"/>
      <Annotations><Tool name="AxleBoxBearing"><Field minExclusive="true"/></Tool></Annotations>
    </ScalarVariable>
    <!-- 10 -->
    <ScalarVariable name="poissonRatio" valueReference="10" causality="parameter" variability="fixed" initial="exact" description="Poisson's ratio nu of rollers and rings [-], in [0, 0.5)">
      <Real min="0" max="0.5" start="0.25"/>
      <Annotations><Tool name="AxleBoxBearing"><Field maxExclusive="true"/></Tool></Annotations>
    </ScalarVariable>
    <!-- 11 -->
    <ScalarVariable name="contactDamping" valueReference="11" causality="parameter" variability="fixed" initial="exact" description="Roller-race contact damping c_rr (contactDampingModel = constant)">
      <Real declaredType="Damping" min="0" start="5"/>
    </ScalarVariable>
    <!-- 12 -->
    <ScalarVariable name="contactDampingModel" valueReference="49" causality="parameter" variability="fixed" initial="exact" description="How the roller contacts are damped: the paper's constant c_rr (default, reproduces the paper's runs) or a damping ratio of each contact's linearised oscillator">
      <Enumeration declaredType="ContactDampingModel" start="1"/>
    </ScalarVariable>
    <!-- 13 -->
    <ScalarVariable name="contactDampingRatio" valueReference="59" causality="parameter" variability="fixed" initial="exact" description="Damping ratio zeta of each roller contact [-], in [0, 1], used when contactDampingModel = dampingRatio: c = 2 zeta sqrt(k_lin m_eff), k_lin = (10/9) K_c delta^(1/9), m_eff = m_b/2 for every contact; 0.15 is the low end of the range Kraemer's c = (0.25-2.5)e-5 s * k gives for Table 1">
      <Real min="0" max="1" start="0.15"/>
      <Annotations><Tool name="AxleBoxBearing"><Field hint="a damping ratio; 1 is critical damping"/></Tool></Annotations>
    </ScalarVariable>
    <!-- 14 -->
    <ScalarVariable name="supportStiffness" valueReference="12" causality="parameter" variability="fixed" initial="exact" description="Stiffness k_o of the support spring between housing and bogie frame (Y and Z)">
      <Real declaredType="Stiffness" min="0" start="2.5e9"/>
      <Annotations><Tool name="AxleBoxBearing"><Field minExclusive="true"/></Tool></Annotations>
    </ScalarVariable>
    <!-- 15 -->
    <ScalarVariable name="supportDamping" valueReference="13" causality="parameter" variability="fixed" initial="exact" description="Damping c_o of the support between housing and bogie frame (Y and Z)">
      <Real declaredType="Damping" min="0" start="1.776e4"/>
    </ScalarVariable>
    <!-- 16 -->
    <ScalarVariable name="wheelRadius" valueReference="14" causality="parameter" variability="fixed" initial="exact" description="Wheel rolling radius R (vehicle speed V = shaftSpeed*R; Zhai's wheel-rail constant)">
      <Real declaredType="Length" min="0" start="0.43"/>
      <Annotations><Tool name="AxleBoxBearing"><Field minExclusive="true"/></Tool></Annotations>
    </ScalarVariable>
    <!-- 17 -->
    <ScalarVariable name="substepSize" valueReference="15" causality="parameter" variability="fixed" initial="exact" description="Fixed internal RK4 substep; the last substep of a doStep may be shorter; must not exceed stableSubstep">
      <Real declaredType="Time" min="1e-9" max="1e-3" start="1e-6"/>
      <Annotations><Tool name="AxleBoxBearing"><Field hint="below 1 ns a millisecond takes a million substeps and the round-off of t = n h dominates"/></Tool></Annotations>
    </ScalarVariable>
    <!-- 18 -->
    <ScalarVariable name="contactStiffnessOverride" valueReference="16" causality="parameter" variability="fixed" initial="exact" description="Roller-race contact stiffness K_c of Q = K_c delta^(10/9); 0 = derive from youngsModulus, poissonRatio and rollerLength (Palmgren)">
      <Real declaredType="ContactStiffness" min="0" start="0"/>
    </ScalarVariable>
    <!-- 19 -->
    <ScalarVariable name="wheelRailConstantOverride" valueReference="17" causality="parameter" variability="fixed" initial="exact" description="Wheel-rail contact constant G of delta = G P^(2/3); 0 = Zhai's formula from wheelRadius">
      <Real declaredType="WheelRailConstant" min="0" start="0"/>
    </ScalarVariable>
    <!-- 20 -->
    <ScalarVariable name="staticWheelLoadOverride" valueReference="18" causality="parameter" variability="fixed" initial="exact" description="Static wheel load P0; 0 = static consistency carBodyLoad + total mass * g (support unloaded at rest)">
      <Real declaredType="Force" min="0" start="0"/>
    </ScalarVariable>
    <!-- 21 -->
    <ScalarVariable name="tractionEnabled" valueReference="20" causality="parameter" variability="fixed" initial="exact" description="Traction (friction) at roller-race contacts on; false = frictionless (for checks)">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- 22 -->
    <ScalarVariable name="firstRollerAzimuth" valueReference="19" causality="parameter" variability="fixed" initial="exact" description="Azimuth theta_1 of roller 1 at t = 0, measured about +X from +Y towards +Z; pi/2 puts roller 1 at the top, the centre of the load zone">
      <Real declaredType="Angle" start="1.5707963267948966"/>
    </ScalarVariable>
    <!-- 23 -->
    <ScalarVariable name="radialClearance" valueReference="30" causality="calculatedParameter" variability="fixed" initial="calculated" description="Radial clearance P_d = d_ro - d_ri - 2 d_b; negative = preload">
      <Real declaredType="Length" displayUnit="um"/>
    </ScalarVariable>
    <!-- 24 -->
    <ScalarVariable name="contactStiffness" valueReference="31" causality="calculatedParameter" variability="fixed" initial="calculated" description="Contact stiffness K_c in use (override or Palmgren)">
      <Real declaredType="ContactStiffness"/>
    </ScalarVariable>
    <!-- 25 -->
    <ScalarVariable name="wheelRailConstant" valueReference="32" causality="calculatedParameter" variability="fixed" initial="calculated" description="Wheel-rail contact constant G in use (override or Zhai)">
      <Real declaredType="WheelRailConstant"/>
    </ScalarVariable>
    <!-- 26 -->
    <ScalarVariable name="staticWheelLoad" valueReference="33" causality="calculatedParameter" variability="fixed" initial="calculated" description="Static wheel load P0 in use (override or static consistency at the initial carBodyLoad)">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <!-- 27 -->
    <ScalarVariable name="pitchDiameter" valueReference="34" causality="calculatedParameter" variability="fixed" initial="calculated" description="Pitch diameter D = (d_ri + d_ro)/2">
      <Real declaredType="Length"/>
    </ScalarVariable>
    <!-- 28 -->
    <ScalarVariable name="stableSubstep" valueReference="35" causality="calculatedParameter" variability="fixed" initial="calculated" description="Largest stable RK4 substep for the contact and support stiffness at these loads">
      <Real declaredType="Time"/>
    </ScalarVariable>
    <!-- 29 -->
    <ScalarVariable name="shaftSpeed" valueReference="40" causality="input" variability="continuous" description="Shaft (inner ring) angular speed about +X (positive turns +Y towards +Z) in rad/s, not rpm (1590 rpm = 166.5 rad/s); |shaftSpeed| &lt;= 650 rad/s (1006 km/h on a 0.43 m wheel), else refused (fmi2Discard)">
      <Real min="-650" max="650" declaredType="AngularVelocity" start="166.504410640259"/>
    </ScalarVariable>
    <!-- 30 -->
    <ScalarVariable name="carBodyLoad" valueReference="41" causality="input" variability="continuous" description="Car-body load W pressing the housing down (along -Z); 0..1e6 N, else refused (fmi2Discard)">
      <Real min="0" max="1e+06" declaredType="Force" start="21250"/>
    </ScalarVariable>
    <!-- 31 -->
    <ScalarVariable name="frameDisplacement.y" valueReference="42" causality="input" variability="continuous" description="Bogie-frame displacement at the support along Y (frame: X shaft axis, Y horizontal, Z vertical up); inside a step it follows the input derivatives, else frameVelocity.y as its rate">
      <Real min="-0.1" max="0.1" declaredType="Length" start="0"/>
    </ScalarVariable>
    <!-- 32 -->
    <ScalarVariable name="frameDisplacement.z" valueReference="43" causality="input" variability="continuous" description="Bogie-frame displacement at the support along Z, positive up (frame: X shaft axis, Y horizontal, Z vertical up); inside a step it follows the input derivatives, else frameVelocity.z as its rate">
      <Real min="-0.1" max="0.1" declaredType="Length" start="0"/>
    </ScalarVariable>
    <!-- 33 -->
    <ScalarVariable name="frameVelocity.y" valueReference="44" causality="input" variability="continuous" description="Bogie-frame velocity at the support along Y (frame: X shaft axis, Y horizontal, Z vertical up)">
      <Real min="-10" max="10" declaredType="Velocity" start="0"/>
    </ScalarVariable>
    <!-- 34 -->
    <ScalarVariable name="frameVelocity.z" valueReference="45" causality="input" variability="continuous" description="Bogie-frame velocity at the support along Z, positive up (frame: X shaft axis, Y horizontal, Z vertical up)">
      <Real min="-10" max="10" declaredType="Velocity" start="0"/>
    </ScalarVariable>
    <!-- 35 -->
    <ScalarVariable name="outerRing.displacement.y" valueReference="100" causality="output" variability="continuous" initial="calculated" description="Displacement of the outer ring (housing) centre along Y (horizontal) from the concentric (geometric) position">
      <Real declaredType="Length"/>
    </ScalarVariable>
    <!-- 36 -->
    <ScalarVariable name="outerRing.displacement.z" valueReference="101" causality="output" variability="continuous" initial="calculated" description="Displacement of the outer ring (housing) centre along Z (vertical, positive up) from the concentric (geometric) position; at rest the rings sit apart by the contact deflections">
      <Real declaredType="Length"/>
    </ScalarVariable>
    <!-- 37 -->
    <ScalarVariable name="outerRing.velocity.y" valueReference="102" causality="output" variability="continuous" initial="calculated" description="Velocity of the outer ring (housing) centre along Y (horizontal)">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 38 -->
    <ScalarVariable name="outerRing.velocity.z" valueReference="103" causality="output" variability="continuous" initial="calculated" description="Velocity of the outer ring (housing) centre along Z (vertical, positive up)">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 39 -->
    <ScalarVariable name="outerRing.acceleration.y" valueReference="104" causality="output" variability="continuous" initial="calculated" description="Acceleration of the outer ring (housing) centre along Y (horizontal)">
      <Real declaredType="Acceleration"/>
    </ScalarVariable>
    <!-- 40 -->
    <ScalarVariable name="outerRing.acceleration.z" valueReference="105" causality="output" variability="continuous" initial="calculated" description="Acceleration of the outer ring (housing) centre along Z (vertical, positive up)">
      <Real declaredType="Acceleration"/>
    </ScalarVariable>
    <!-- 41 -->
    <ScalarVariable name="innerRing.displacement.y" valueReference="110" causality="output" variability="continuous" initial="calculated" description="Displacement of the inner ring (wheelset) centre along Y (horizontal) from the concentric (geometric) position">
      <Real declaredType="Length"/>
    </ScalarVariable>
    <!-- 42 -->
    <ScalarVariable name="innerRing.displacement.z" valueReference="111" causality="output" variability="continuous" initial="calculated" description="Displacement of the inner ring (wheelset) centre along Z (vertical, positive up) from the concentric (geometric) position; at rest the rings sit apart by the contact deflections">
      <Real declaredType="Length"/>
    </ScalarVariable>
    <!-- 43 -->
    <ScalarVariable name="innerRing.velocity.y" valueReference="112" causality="output" variability="continuous" initial="calculated" description="Velocity of the inner ring (wheelset) centre along Y (horizontal)">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 44 -->
    <ScalarVariable name="innerRing.velocity.z" valueReference="113" causality="output" variability="continuous" initial="calculated" description="Velocity of the inner ring (wheelset) centre along Z (vertical, positive up)">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 45 -->
    <ScalarVariable name="innerRing.acceleration.y" valueReference="114" causality="output" variability="continuous" initial="calculated" description="Acceleration of the inner ring (wheelset) centre along Y (horizontal)">
      <Real declaredType="Acceleration"/>
    </ScalarVariable>
    <!-- 46 -->
    <ScalarVariable name="innerRing.acceleration.z" valueReference="115" causality="output" variability="continuous" initial="calculated" description="Acceleration of the inner ring (wheelset) centre along Z (vertical, positive up)">
      <Real declaredType="Acceleration"/>
    </ScalarVariable>
    <!-- 47 -->
    <ScalarVariable name="wheelRailForce" valueReference="120" causality="output" variability="continuous" initial="calculated" description="Wheel-rail normal contact force P (compression positive, 0 when contact is lost)">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <!-- 48 -->
    <ScalarVariable name="supportForce.y" valueReference="121" causality="output" variability="continuous" initial="calculated" description="Force the support spring-damper exerts on the housing along Y; the bogie frame receives the opposite">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <!-- 49 -->
    <ScalarVariable name="supportForce.z" valueReference="122" causality="output" variability="continuous" initial="calculated" description="Force the support spring-damper exerts on the housing along Z (positive up); the bogie frame receives the opposite">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <!-- 50 -->
    <ScalarVariable name="cageSpeed" valueReference="123" causality="output" variability="continuous" initial="calculated" description="Cage (mean roller orbit) angular speed about +X">
      <Real declaredType="AngularVelocity"/>
    </ScalarVariable>
    <!-- 51 -->
    <ScalarVariable name="frictionTorque" valueReference="124" causality="output" variability="continuous" initial="calculated" description="Torque about +X the shaft drive must supply to hold the prescribed speed against the roller contacts on the inner ring: the model's traction (about 1.3e-3 N m healthy at 1590 rpm, a thousandth of a real axle-box bearing's torque, whose rolling resistance, lubricant drag and cage the model leaves out: bearingFrictionTorque estimates that) and, with an inner-race defect, the pit's torque (positive resists a positive shaftSpeed)">
      <Real declaredType="Torque"/>
    </ScalarVariable>
    <!-- 52 -->
    <ScalarVariable name="minimumRollerGap" valueReference="125" causality="output" variability="continuous" initial="calculated" description="Smallest surface gap between neighbouring rollers (no cage: they may touch; negative = compressed roller-roller contact)">
      <Real declaredType="Length"/>
    </ScalarVariable>
    <!-- 53 -->
    <ScalarVariable name="wheelRailContactLost" valueReference="126" causality="output" variability="discrete" initial="calculated" description="True when the wheel-rail contact is lost at this communication point or was lost at any substep of the last step (P = 0); a warning is logged the first time">
      <Boolean/>
    </ScalarVariable>
    <!-- 54 -->
    <ScalarVariable name="frequency.shaft" valueReference="130" causality="output" variability="continuous" initial="calculated" description="Shaft rotation frequency f_w = |shaftSpeed|/(2 pi)">
      <Real declaredType="Frequency"/>
    </ScalarVariable>
    <!-- 55 -->
    <ScalarVariable name="frequency.cage" valueReference="131" causality="output" variability="continuous" initial="calculated" description="Cage frequency f_c = f_w/2 (1 - d_b/D)">
      <Real declaredType="Frequency"/>
    </ScalarVariable>
    <!-- 56 -->
    <ScalarVariable name="frequency.varyingCompliance" valueReference="132" causality="output" variability="continuous" initial="calculated" description="Varying-compliance frequency f_vc = f_w r_i N_b/(r_i + r_o)">
      <Real declaredType="Frequency"/>
    </ScalarVariable>
    <!-- 57 -->
    <ScalarVariable name="frequency.outerRacePass" valueReference="133" causality="output" variability="continuous" initial="calculated" description="Outer-race defect pass frequency f_o = N_b f_c">
      <Real declaredType="Frequency"/>
    </ScalarVariable>
    <!-- 58 -->
    <ScalarVariable name="frequency.innerRacePass" valueReference="134" causality="output" variability="continuous" initial="calculated" description="Inner-race defect pass frequency f_i = N_b (f_w - f_c)">
      <Real declaredType="Frequency"/>
    </ScalarVariable>
    <!-- 59 -->
    <ScalarVariable name="frequency.rollerSpin" valueReference="135" causality="output" variability="continuous" initial="calculated" description="Roller spin frequency relative to the cage f_r = f_w D/(2 d_b) (1 - (d_b/D)^2)">
      <Real declaredType="Frequency"/>
    </ScalarVariable>
    <!-- 60 -->
    <ScalarVariable name="roller[1].innerLoad" valueReference="1001" causality="output" variability="continuous" initial="calculated" description="Contact load between roller 1 and the inner race (compression positive; 0 for k &gt; rollerCount)">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <!-- 61 -->
    <ScalarVariable name="roller[2].innerLoad" valueReference="1002" causality="output" variability="continuous" initial="calculated" description="Contact load between roller 2 and the inner race (compression positive; 0 for k &gt; rollerCount)">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <!-- 62 -->
    <ScalarVariable name="roller[3].innerLoad" valueReference="1003" causality="output" variability="continuous" initial="calculated" description="Contact load between roller 3 and the inner race (compression positive; 0 for k &gt; rollerCount)">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <!-- 63 -->
    <ScalarVariable name="roller[4].innerLoad" valueReference="1004" causality="output" variability="continuous" initial="calculated" description="Contact load between roller 4 and the inner race (compression positive; 0 for k &gt; rollerCount)">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <!-- 64 -->
    <ScalarVariable name="roller[5].innerLoad" valueReference="1005" causality="output" variability="continuous" initial="calculated" description="Contact load between roller 5 and the inner race (compression positive; 0 for k &gt; rollerCount)">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <!-- 65 -->
    <ScalarVariable name="roller[6].innerLoad" valueReference="1006" causality="output" variability="continuous" initial="calculated" description="Contact load between roller 6 and the inner race (compression positive; 0 for k &gt; rollerCount)">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <!-- 66 -->
    <ScalarVariable name="roller[7].innerLoad" valueReference="1007" causality="output" variability="continuous" initial="calculated" description="Contact load between roller 7 and the inner race (compression positive; 0 for k &gt; rollerCount)">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <!-- 67 -->
    <ScalarVariable name="roller[8].innerLoad" valueReference="1008" causality="output" variability="continuous" initial="calculated" description="Contact load between roller 8 and the inner race (compression positive; 0 for k &gt; rollerCount)">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <!-- 68 -->
    <ScalarVariable name="roller[9].innerLoad" valueReference="1009" causality="output" variability="continuous" initial="calculated" description="Contact load between roller 9 and the inner race (compression positive; 0 for k &gt; rollerCount)">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <!-- 69 -->
    <ScalarVariable name="roller[10].innerLoad" valueReference="1010" causality="output" variability="continuous" initial="calculated" description="Contact load between roller 10 and the inner race (compression positive; 0 for k &gt; rollerCount)">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <!-- 70 -->
    <ScalarVariable name="roller[11].innerLoad" valueReference="1011" causality="output" variability="continuous" initial="calculated" description="Contact load between roller 11 and the inner race (compression positive; 0 for k &gt; rollerCount)">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <!-- 71 -->
    <ScalarVariable name="roller[12].innerLoad" valueReference="1012" causality="output" variability="continuous" initial="calculated" description="Contact load between roller 12 and the inner race (compression positive; 0 for k &gt; rollerCount)">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <!-- 72 -->
    <ScalarVariable name="roller[13].innerLoad" valueReference="1013" causality="output" variability="continuous" initial="calculated" description="Contact load between roller 13 and the inner race (compression positive; 0 for k &gt; rollerCount)">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <!-- 73 -->
    <ScalarVariable name="roller[14].innerLoad" valueReference="1014" causality="output" variability="continuous" initial="calculated" description="Contact load between roller 14 and the inner race (compression positive; 0 for k &gt; rollerCount)">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <!-- 74 -->
    <ScalarVariable name="roller[15].innerLoad" valueReference="1015" causality="output" variability="continuous" initial="calculated" description="Contact load between roller 15 and the inner race (compression positive; 0 for k &gt; rollerCount)">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <!-- 75 -->
    <ScalarVariable name="roller[16].innerLoad" valueReference="1016" causality="output" variability="continuous" initial="calculated" description="Contact load between roller 16 and the inner race (compression positive; 0 for k &gt; rollerCount)">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <!-- 76 -->
    <ScalarVariable name="roller[17].innerLoad" valueReference="1017" causality="output" variability="continuous" initial="calculated" description="Contact load between roller 17 and the inner race (compression positive; 0 for k &gt; rollerCount)">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <!-- 77 -->
    <ScalarVariable name="roller[18].innerLoad" valueReference="1018" causality="output" variability="continuous" initial="calculated" description="Contact load between roller 18 and the inner race (compression positive; 0 for k &gt; rollerCount)">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <!-- 78 -->
    <ScalarVariable name="roller[19].innerLoad" valueReference="1019" causality="output" variability="continuous" initial="calculated" description="Contact load between roller 19 and the inner race (compression positive; 0 for k &gt; rollerCount)">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <!-- 79 -->
    <ScalarVariable name="roller[20].innerLoad" valueReference="1020" causality="output" variability="continuous" initial="calculated" description="Contact load between roller 20 and the inner race (compression positive; 0 for k &gt; rollerCount)">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <!-- 80 -->
    <ScalarVariable name="roller[21].innerLoad" valueReference="1021" causality="output" variability="continuous" initial="calculated" description="Contact load between roller 21 and the inner race (compression positive; 0 for k &gt; rollerCount)">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <!-- 81 -->
    <ScalarVariable name="roller[22].innerLoad" valueReference="1022" causality="output" variability="continuous" initial="calculated" description="Contact load between roller 22 and the inner race (compression positive; 0 for k &gt; rollerCount)">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <!-- 82 -->
    <ScalarVariable name="roller[23].innerLoad" valueReference="1023" causality="output" variability="continuous" initial="calculated" description="Contact load between roller 23 and the inner race (compression positive; 0 for k &gt; rollerCount)">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <!-- 83 -->
    <ScalarVariable name="roller[24].innerLoad" valueReference="1024" causality="output" variability="continuous" initial="calculated" description="Contact load between roller 24 and the inner race (compression positive; 0 for k &gt; rollerCount)">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <!-- 84 -->
    <ScalarVariable name="roller[25].innerLoad" valueReference="1025" causality="output" variability="continuous" initial="calculated" description="Contact load between roller 25 and the inner race (compression positive; 0 for k &gt; rollerCount)">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <!-- 85 -->
    <ScalarVariable name="roller[26].innerLoad" valueReference="1026" causality="output" variability="continuous" initial="calculated" description="Contact load between roller 26 and the inner race (compression positive; 0 for k &gt; rollerCount)">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <!-- 86 -->
    <ScalarVariable name="roller[27].innerLoad" valueReference="1027" causality="output" variability="continuous" initial="calculated" description="Contact load between roller 27 and the inner race (compression positive; 0 for k &gt; rollerCount)">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <!-- 87 -->
    <ScalarVariable name="roller[28].innerLoad" valueReference="1028" causality="output" variability="continuous" initial="calculated" description="Contact load between roller 28 and the inner race (compression positive; 0 for k &gt; rollerCount)">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <!-- 88 -->
    <ScalarVariable name="roller[29].innerLoad" valueReference="1029" causality="output" variability="continuous" initial="calculated" description="Contact load between roller 29 and the inner race (compression positive; 0 for k &gt; rollerCount)">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <!-- 89 -->
    <ScalarVariable name="roller[30].innerLoad" valueReference="1030" causality="output" variability="continuous" initial="calculated" description="Contact load between roller 30 and the inner race (compression positive; 0 for k &gt; rollerCount)">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <!-- 90 -->
    <ScalarVariable name="roller[31].innerLoad" valueReference="1031" causality="output" variability="continuous" initial="calculated" description="Contact load between roller 31 and the inner race (compression positive; 0 for k &gt; rollerCount)">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <!-- 91 -->
    <ScalarVariable name="roller[32].innerLoad" valueReference="1032" causality="output" variability="continuous" initial="calculated" description="Contact load between roller 32 and the inner race (compression positive; 0 for k &gt; rollerCount)">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <!-- 92 -->
    <ScalarVariable name="roller[33].innerLoad" valueReference="1033" causality="output" variability="continuous" initial="calculated" description="Contact load between roller 33 and the inner race (compression positive; 0 for k &gt; rollerCount)">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <!-- 93 -->
    <ScalarVariable name="roller[34].innerLoad" valueReference="1034" causality="output" variability="continuous" initial="calculated" description="Contact load between roller 34 and the inner race (compression positive; 0 for k &gt; rollerCount)">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <!-- 94 -->
    <ScalarVariable name="roller[35].innerLoad" valueReference="1035" causality="output" variability="continuous" initial="calculated" description="Contact load between roller 35 and the inner race (compression positive; 0 for k &gt; rollerCount)">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <!-- 95 -->
    <ScalarVariable name="roller[36].innerLoad" valueReference="1036" causality="output" variability="continuous" initial="calculated" description="Contact load between roller 36 and the inner race (compression positive; 0 for k &gt; rollerCount)">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <!-- 96 -->
    <ScalarVariable name="roller[37].innerLoad" valueReference="1037" causality="output" variability="continuous" initial="calculated" description="Contact load between roller 37 and the inner race (compression positive; 0 for k &gt; rollerCount)">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <!-- 97 -->
    <ScalarVariable name="roller[38].innerLoad" valueReference="1038" causality="output" variability="continuous" initial="calculated" description="Contact load between roller 38 and the inner race (compression positive; 0 for k &gt; rollerCount)">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <!-- 98 -->
    <ScalarVariable name="roller[39].innerLoad" valueReference="1039" causality="output" variability="continuous" initial="calculated" description="Contact load between roller 39 and the inner race (compression positive; 0 for k &gt; rollerCount)">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <!-- 99 -->
    <ScalarVariable name="roller[40].innerLoad" valueReference="1040" causality="output" variability="continuous" initial="calculated" description="Contact load between roller 40 and the inner race (compression positive; 0 for k &gt; rollerCount)">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <!-- 100 -->
    <ScalarVariable name="roller[1].outerLoad" valueReference="2001" causality="output" variability="continuous" initial="calculated" description="Contact load between roller 1 and the outer race (compression positive; 0 for k &gt; rollerCount)">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <!-- 101 -->
    <ScalarVariable name="roller[2].outerLoad" valueReference="2002" causality="output" variability="continuous" initial="calculated" description="Contact load between roller 2 and the outer race (compression positive; 0 for k &gt; rollerCount)">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <!-- 102 -->
    <ScalarVariable name="roller[3].outerLoad" valueReference="2003" causality="output" variability="continuous" initial="calculated" description="Contact load between roller 3 and the outer race (compression positive; 0 for k &gt; rollerCount)">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <!-- 103 -->
    <ScalarVariable name="roller[4].outerLoad" valueReference="2004" causality="output" variability="continuous" initial="calculated" description="Contact load between roller 4 and the outer race (compression positive; 0 for k &gt; rollerCount)">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <!-- 104 -->
    <ScalarVariable name="roller[5].outerLoad" valueReference="2005" causality="output" variability="continuous" initial="calculated" description="Contact load between roller 5 and the outer race (compression positive; 0 for k &gt; rollerCount)">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <!-- 105 -->
    <ScalarVariable name="roller[6].outerLoad" valueReference="2006" causality="output" variability="continuous" initial="calculated" description="Contact load between roller 6 and the outer race (compression positive; 0 for k &gt; rollerCount)">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <!-- 106 -->
    <ScalarVariable name="roller[7].outerLoad" valueReference="2007" causality="output" variability="continuous" initial="calculated" description="Contact load between roller 7 and the outer race (compression positive; 0 for k &gt; rollerCount)">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <!-- 107 -->
    <ScalarVariable name="roller[8].outerLoad" valueReference="2008" causality="output" variability="continuous" initial="calculated" description="Contact load between roller 8 and the outer race (compression positive; 0 for k &gt; rollerCount)">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <!-- 108 -->
    <ScalarVariable name="roller[9].outerLoad" valueReference="2009" causality="output" variability="continuous" initial="calculated" description="Contact load between roller 9 and the outer race (compression positive; 0 for k &gt; rollerCount)">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <!-- 109 -->
    <ScalarVariable name="roller[10].outerLoad" valueReference="2010" causality="output" variability="continuous" initial="calculated" description="Contact load between roller 10 and the outer race (compression positive; 0 for k &gt; rollerCount)">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <!-- 110 -->
    <ScalarVariable name="roller[11].outerLoad" valueReference="2011" causality="output" variability="continuous" initial="calculated" description="Contact load between roller 11 and the outer race (compression positive; 0 for k &gt; rollerCount)">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <!-- 111 -->
    <ScalarVariable name="roller[12].outerLoad" valueReference="2012" causality="output" variability="continuous" initial="calculated" description="Contact load between roller 12 and the outer race (compression positive; 0 for k &gt; rollerCount)">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <!-- 112 -->
    <ScalarVariable name="roller[13].outerLoad" valueReference="2013" causality="output" variability="continuous" initial="calculated" description="Contact load between roller 13 and the outer race (compression positive; 0 for k &gt; rollerCount)">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <!-- 113 -->
    <ScalarVariable name="roller[14].outerLoad" valueReference="2014" causality="output" variability="continuous" initial="calculated" description="Contact load between roller 14 and the outer race (compression positive; 0 for k &gt; rollerCount)">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <!-- 114 -->
    <ScalarVariable name="roller[15].outerLoad" valueReference="2015" causality="output" variability="continuous" initial="calculated" description="Contact load between roller 15 and the outer race (compression positive; 0 for k &gt; rollerCount)">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <!-- 115 -->
    <ScalarVariable name="roller[16].outerLoad" valueReference="2016" causality="output" variability="continuous" initial="calculated" description="Contact load between roller 16 and the outer race (compression positive; 0 for k &gt; rollerCount)">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <!-- 116 -->
    <ScalarVariable name="roller[17].outerLoad" valueReference="2017" causality="output" variability="continuous" initial="calculated" description="Contact load between roller 17 and the outer race (compression positive; 0 for k &gt; rollerCount)">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <!-- 117 -->
    <ScalarVariable name="roller[18].outerLoad" valueReference="2018" causality="output" variability="continuous" initial="calculated" description="Contact load between roller 18 and the outer race (compression positive; 0 for k &gt; rollerCount)">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <!-- 118 -->
    <ScalarVariable name="roller[19].outerLoad" valueReference="2019" causality="output" variability="continuous" initial="calculated" description="Contact load between roller 19 and the outer race (compression positive; 0 for k &gt; rollerCount)">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <!-- 119 -->
    <ScalarVariable name="roller[20].outerLoad" valueReference="2020" causality="output" variability="continuous" initial="calculated" description="Contact load between roller 20 and the outer race (compression positive; 0 for k &gt; rollerCount)">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <!-- 120 -->
    <ScalarVariable name="roller[21].outerLoad" valueReference="2021" causality="output" variability="continuous" initial="calculated" description="Contact load between roller 21 and the outer race (compression positive; 0 for k &gt; rollerCount)">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <!-- 121 -->
    <ScalarVariable name="roller[22].outerLoad" valueReference="2022" causality="output" variability="continuous" initial="calculated" description="Contact load between roller 22 and the outer race (compression positive; 0 for k &gt; rollerCount)">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <!-- 122 -->
    <ScalarVariable name="roller[23].outerLoad" valueReference="2023" causality="output" variability="continuous" initial="calculated" description="Contact load between roller 23 and the outer race (compression positive; 0 for k &gt; rollerCount)">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <!-- 123 -->
    <ScalarVariable name="roller[24].outerLoad" valueReference="2024" causality="output" variability="continuous" initial="calculated" description="Contact load between roller 24 and the outer race (compression positive; 0 for k &gt; rollerCount)">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <!-- 124 -->
    <ScalarVariable name="roller[25].outerLoad" valueReference="2025" causality="output" variability="continuous" initial="calculated" description="Contact load between roller 25 and the outer race (compression positive; 0 for k &gt; rollerCount)">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <!-- 125 -->
    <ScalarVariable name="roller[26].outerLoad" valueReference="2026" causality="output" variability="continuous" initial="calculated" description="Contact load between roller 26 and the outer race (compression positive; 0 for k &gt; rollerCount)">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <!-- 126 -->
    <ScalarVariable name="roller[27].outerLoad" valueReference="2027" causality="output" variability="continuous" initial="calculated" description="Contact load between roller 27 and the outer race (compression positive; 0 for k &gt; rollerCount)">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <!-- 127 -->
    <ScalarVariable name="roller[28].outerLoad" valueReference="2028" causality="output" variability="continuous" initial="calculated" description="Contact load between roller 28 and the outer race (compression positive; 0 for k &gt; rollerCount)">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <!-- 128 -->
    <ScalarVariable name="roller[29].outerLoad" valueReference="2029" causality="output" variability="continuous" initial="calculated" description="Contact load between roller 29 and the outer race (compression positive; 0 for k &gt; rollerCount)">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <!-- 129 -->
    <ScalarVariable name="roller[30].outerLoad" valueReference="2030" causality="output" variability="continuous" initial="calculated" description="Contact load between roller 30 and the outer race (compression positive; 0 for k &gt; rollerCount)">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <!-- 130 -->
    <ScalarVariable name="roller[31].outerLoad" valueReference="2031" causality="output" variability="continuous" initial="calculated" description="Contact load between roller 31 and the outer race (compression positive; 0 for k &gt; rollerCount)">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <!-- 131 -->
    <ScalarVariable name="roller[32].outerLoad" valueReference="2032" causality="output" variability="continuous" initial="calculated" description="Contact load between roller 32 and the outer race (compression positive; 0 for k &gt; rollerCount)">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <!-- 132 -->
    <ScalarVariable name="roller[33].outerLoad" valueReference="2033" causality="output" variability="continuous" initial="calculated" description="Contact load between roller 33 and the outer race (compression positive; 0 for k &gt; rollerCount)">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <!-- 133 -->
    <ScalarVariable name="roller[34].outerLoad" valueReference="2034" causality="output" variability="continuous" initial="calculated" description="Contact load between roller 34 and the outer race (compression positive; 0 for k &gt; rollerCount)">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <!-- 134 -->
    <ScalarVariable name="roller[35].outerLoad" valueReference="2035" causality="output" variability="continuous" initial="calculated" description="Contact load between roller 35 and the outer race (compression positive; 0 for k &gt; rollerCount)">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <!-- 135 -->
    <ScalarVariable name="roller[36].outerLoad" valueReference="2036" causality="output" variability="continuous" initial="calculated" description="Contact load between roller 36 and the outer race (compression positive; 0 for k &gt; rollerCount)">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <!-- 136 -->
    <ScalarVariable name="roller[37].outerLoad" valueReference="2037" causality="output" variability="continuous" initial="calculated" description="Contact load between roller 37 and the outer race (compression positive; 0 for k &gt; rollerCount)">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <!-- 137 -->
    <ScalarVariable name="roller[38].outerLoad" valueReference="2038" causality="output" variability="continuous" initial="calculated" description="Contact load between roller 38 and the outer race (compression positive; 0 for k &gt; rollerCount)">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <!-- 138 -->
    <ScalarVariable name="roller[39].outerLoad" valueReference="2039" causality="output" variability="continuous" initial="calculated" description="Contact load between roller 39 and the outer race (compression positive; 0 for k &gt; rollerCount)">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <!-- 139 -->
    <ScalarVariable name="roller[40].outerLoad" valueReference="2040" causality="output" variability="continuous" initial="calculated" description="Contact load between roller 40 and the outer race (compression positive; 0 for k &gt; rollerCount)">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <!-- 140 -->
    <ScalarVariable name="roller[1].azimuth" valueReference="3001" causality="output" variability="continuous" initial="calculated" description="Azimuth of roller 1 about +X from +Y towards +Z (load zone at the top, pi/2; 0 for k &gt; rollerCount)">
      <Real declaredType="Angle"/>
    </ScalarVariable>
    <!-- 141 -->
    <ScalarVariable name="roller[2].azimuth" valueReference="3002" causality="output" variability="continuous" initial="calculated" description="Azimuth of roller 2 about +X from +Y towards +Z (load zone at the top, pi/2; 0 for k &gt; rollerCount)">
      <Real declaredType="Angle"/>
    </ScalarVariable>
    <!-- 142 -->
    <ScalarVariable name="roller[3].azimuth" valueReference="3003" causality="output" variability="continuous" initial="calculated" description="Azimuth of roller 3 about +X from +Y towards +Z (load zone at the top, pi/2; 0 for k &gt; rollerCount)">
      <Real declaredType="Angle"/>
    </ScalarVariable>
    <!-- 143 -->
    <ScalarVariable name="roller[4].azimuth" valueReference="3004" causality="output" variability="continuous" initial="calculated" description="Azimuth of roller 4 about +X from +Y towards +Z (load zone at the top, pi/2; 0 for k &gt; rollerCount)">
      <Real declaredType="Angle"/>
    </ScalarVariable>
    <!-- 144 -->
    <ScalarVariable name="roller[5].azimuth" valueReference="3005" causality="output" variability="continuous" initial="calculated" description="Azimuth of roller 5 about +X from +Y towards +Z (load zone at the top, pi/2; 0 for k &gt; rollerCount)">
      <Real declaredType="Angle"/>
    </ScalarVariable>
    <!-- 145 -->
    <ScalarVariable name="roller[6].azimuth" valueReference="3006" causality="output" variability="continuous" initial="calculated" description="Azimuth of roller 6 about +X from +Y towards +Z (load zone at the top, pi/2; 0 for k &gt; rollerCount)">
      <Real declaredType="Angle"/>
    </ScalarVariable>
    <!-- 146 -->
    <ScalarVariable name="roller[7].azimuth" valueReference="3007" causality="output" variability="continuous" initial="calculated" description="Azimuth of roller 7 about +X from +Y towards +Z (load zone at the top, pi/2; 0 for k &gt; rollerCount)">
      <Real declaredType="Angle"/>
    </ScalarVariable>
    <!-- 147 -->
    <ScalarVariable name="roller[8].azimuth" valueReference="3008" causality="output" variability="continuous" initial="calculated" description="Azimuth of roller 8 about +X from +Y towards +Z (load zone at the top, pi/2; 0 for k &gt; rollerCount)">
      <Real declaredType="Angle"/>
    </ScalarVariable>
    <!-- 148 -->
    <ScalarVariable name="roller[9].azimuth" valueReference="3009" causality="output" variability="continuous" initial="calculated" description="Azimuth of roller 9 about +X from +Y towards +Z (load zone at the top, pi/2; 0 for k &gt; rollerCount)">
      <Real declaredType="Angle"/>
    </ScalarVariable>
    <!-- 149 -->
    <ScalarVariable name="roller[10].azimuth" valueReference="3010" causality="output" variability="continuous" initial="calculated" description="Azimuth of roller 10 about +X from +Y towards +Z (load zone at the top, pi/2; 0 for k &gt; rollerCount)">
      <Real declaredType="Angle"/>
    </ScalarVariable>
    <!-- 150 -->
    <ScalarVariable name="roller[11].azimuth" valueReference="3011" causality="output" variability="continuous" initial="calculated" description="Azimuth of roller 11 about +X from +Y towards +Z (load zone at the top, pi/2; 0 for k &gt; rollerCount)">
      <Real declaredType="Angle"/>
    </ScalarVariable>
    <!-- 151 -->
    <ScalarVariable name="roller[12].azimuth" valueReference="3012" causality="output" variability="continuous" initial="calculated" description="Azimuth of roller 12 about +X from +Y towards +Z (load zone at the top, pi/2; 0 for k &gt; rollerCount)">
      <Real declaredType="Angle"/>
    </ScalarVariable>
    <!-- 152 -->
    <ScalarVariable name="roller[13].azimuth" valueReference="3013" causality="output" variability="continuous" initial="calculated" description="Azimuth of roller 13 about +X from +Y towards +Z (load zone at the top, pi/2; 0 for k &gt; rollerCount)">
      <Real declaredType="Angle"/>
    </ScalarVariable>
    <!-- 153 -->
    <ScalarVariable name="roller[14].azimuth" valueReference="3014" causality="output" variability="continuous" initial="calculated" description="Azimuth of roller 14 about +X from +Y towards +Z (load zone at the top, pi/2; 0 for k &gt; rollerCount)">
      <Real declaredType="Angle"/>
    </ScalarVariable>
    <!-- 154 -->
    <ScalarVariable name="roller[15].azimuth" valueReference="3015" causality="output" variability="continuous" initial="calculated" description="Azimuth of roller 15 about +X from +Y towards +Z (load zone at the top, pi/2; 0 for k &gt; rollerCount)">
      <Real declaredType="Angle"/>
    </ScalarVariable>
    <!-- 155 -->
    <ScalarVariable name="roller[16].azimuth" valueReference="3016" causality="output" variability="continuous" initial="calculated" description="Azimuth of roller 16 about +X from +Y towards +Z (load zone at the top, pi/2; 0 for k &gt; rollerCount)">
      <Real declaredType="Angle"/>
    </ScalarVariable>
    <!-- 156 -->
    <ScalarVariable name="roller[17].azimuth" valueReference="3017" causality="output" variability="continuous" initial="calculated" description="Azimuth of roller 17 about +X from +Y towards +Z (load zone at the top, pi/2; 0 for k &gt; rollerCount)">
      <Real declaredType="Angle"/>
    </ScalarVariable>
    <!-- 157 -->
    <ScalarVariable name="roller[18].azimuth" valueReference="3018" causality="output" variability="continuous" initial="calculated" description="Azimuth of roller 18 about +X from +Y towards +Z (load zone at the top, pi/2; 0 for k &gt; rollerCount)">
      <Real declaredType="Angle"/>
    </ScalarVariable>
    <!-- 158 -->
    <ScalarVariable name="roller[19].azimuth" valueReference="3019" causality="output" variability="continuous" initial="calculated" description="Azimuth of roller 19 about +X from +Y towards +Z (load zone at the top, pi/2; 0 for k &gt; rollerCount)">
      <Real declaredType="Angle"/>
    </ScalarVariable>
    <!-- 159 -->
    <ScalarVariable name="roller[20].azimuth" valueReference="3020" causality="output" variability="continuous" initial="calculated" description="Azimuth of roller 20 about +X from +Y towards +Z (load zone at the top, pi/2; 0 for k &gt; rollerCount)">
      <Real declaredType="Angle"/>
    </ScalarVariable>
    <!-- 160 -->
    <ScalarVariable name="roller[21].azimuth" valueReference="3021" causality="output" variability="continuous" initial="calculated" description="Azimuth of roller 21 about +X from +Y towards +Z (load zone at the top, pi/2; 0 for k &gt; rollerCount)">
      <Real declaredType="Angle"/>
    </ScalarVariable>
    <!-- 161 -->
    <ScalarVariable name="roller[22].azimuth" valueReference="3022" causality="output" variability="continuous" initial="calculated" description="Azimuth of roller 22 about +X from +Y towards +Z (load zone at the top, pi/2; 0 for k &gt; rollerCount)">
      <Real declaredType="Angle"/>
    </ScalarVariable>
    <!-- 162 -->
    <ScalarVariable name="roller[23].azimuth" valueReference="3023" causality="output" variability="continuous" initial="calculated" description="Azimuth of roller 23 about +X from +Y towards +Z (load zone at the top, pi/2; 0 for k &gt; rollerCount)">
      <Real declaredType="Angle"/>
    </ScalarVariable>
    <!-- 163 -->
    <ScalarVariable name="roller[24].azimuth" valueReference="3024" causality="output" variability="continuous" initial="calculated" description="Azimuth of roller 24 about +X from +Y towards +Z (load zone at the top, pi/2; 0 for k &gt; rollerCount)">
      <Real declaredType="Angle"/>
    </ScalarVariable>
    <!-- 164 -->
    <ScalarVariable name="roller[25].azimuth" valueReference="3025" causality="output" variability="continuous" initial="calculated" description="Azimuth of roller 25 about +X from +Y towards +Z (load zone at the top, pi/2; 0 for k &gt; rollerCount)">
      <Real declaredType="Angle"/>
    </ScalarVariable>
    <!-- 165 -->
    <ScalarVariable name="roller[26].azimuth" valueReference="3026" causality="output" variability="continuous" initial="calculated" description="Azimuth of roller 26 about +X from +Y towards +Z (load zone at the top, pi/2; 0 for k &gt; rollerCount)">
      <Real declaredType="Angle"/>
    </ScalarVariable>
    <!-- 166 -->
    <ScalarVariable name="roller[27].azimuth" valueReference="3027" causality="output" variability="continuous" initial="calculated" description="Azimuth of roller 27 about +X from +Y towards +Z (load zone at the top, pi/2; 0 for k &gt; rollerCount)">
      <Real declaredType="Angle"/>
    </ScalarVariable>
    <!-- 167 -->
    <ScalarVariable name="roller[28].azimuth" valueReference="3028" causality="output" variability="continuous" initial="calculated" description="Azimuth of roller 28 about +X from +Y towards +Z (load zone at the top, pi/2; 0 for k &gt; rollerCount)">
      <Real declaredType="Angle"/>
    </ScalarVariable>
    <!-- 168 -->
    <ScalarVariable name="roller[29].azimuth" valueReference="3029" causality="output" variability="continuous" initial="calculated" description="Azimuth of roller 29 about +X from +Y towards +Z (load zone at the top, pi/2; 0 for k &gt; rollerCount)">
      <Real declaredType="Angle"/>
    </ScalarVariable>
    <!-- 169 -->
    <ScalarVariable name="roller[30].azimuth" valueReference="3030" causality="output" variability="continuous" initial="calculated" description="Azimuth of roller 30 about +X from +Y towards +Z (load zone at the top, pi/2; 0 for k &gt; rollerCount)">
      <Real declaredType="Angle"/>
    </ScalarVariable>
    <!-- 170 -->
    <ScalarVariable name="roller[31].azimuth" valueReference="3031" causality="output" variability="continuous" initial="calculated" description="Azimuth of roller 31 about +X from +Y towards +Z (load zone at the top, pi/2; 0 for k &gt; rollerCount)">
      <Real declaredType="Angle"/>
    </ScalarVariable>
    <!-- 171 -->
    <ScalarVariable name="roller[32].azimuth" valueReference="3032" causality="output" variability="continuous" initial="calculated" description="Azimuth of roller 32 about +X from +Y towards +Z (load zone at the top, pi/2; 0 for k &gt; rollerCount)">
      <Real declaredType="Angle"/>
    </ScalarVariable>
    <!-- 172 -->
    <ScalarVariable name="roller[33].azimuth" valueReference="3033" causality="output" variability="continuous" initial="calculated" description="Azimuth of roller 33 about +X from +Y towards +Z (load zone at the top, pi/2; 0 for k &gt; rollerCount)">
      <Real declaredType="Angle"/>
    </ScalarVariable>
    <!-- 173 -->
    <ScalarVariable name="roller[34].azimuth" valueReference="3034" causality="output" variability="continuous" initial="calculated" description="Azimuth of roller 34 about +X from +Y towards +Z (load zone at the top, pi/2; 0 for k &gt; rollerCount)">
      <Real declaredType="Angle"/>
    </ScalarVariable>
    <!-- 174 -->
    <ScalarVariable name="roller[35].azimuth" valueReference="3035" causality="output" variability="continuous" initial="calculated" description="Azimuth of roller 35 about +X from +Y towards +Z (load zone at the top, pi/2; 0 for k &gt; rollerCount)">
      <Real declaredType="Angle"/>
    </ScalarVariable>
    <!-- 175 -->
    <ScalarVariable name="roller[36].azimuth" valueReference="3036" causality="output" variability="continuous" initial="calculated" description="Azimuth of roller 36 about +X from +Y towards +Z (load zone at the top, pi/2; 0 for k &gt; rollerCount)">
      <Real declaredType="Angle"/>
    </ScalarVariable>
    <!-- 176 -->
    <ScalarVariable name="roller[37].azimuth" valueReference="3037" causality="output" variability="continuous" initial="calculated" description="Azimuth of roller 37 about +X from +Y towards +Z (load zone at the top, pi/2; 0 for k &gt; rollerCount)">
      <Real declaredType="Angle"/>
    </ScalarVariable>
    <!-- 177 -->
    <ScalarVariable name="roller[38].azimuth" valueReference="3038" causality="output" variability="continuous" initial="calculated" description="Azimuth of roller 38 about +X from +Y towards +Z (load zone at the top, pi/2; 0 for k &gt; rollerCount)">
      <Real declaredType="Angle"/>
    </ScalarVariable>
    <!-- 178 -->
    <ScalarVariable name="roller[39].azimuth" valueReference="3039" causality="output" variability="continuous" initial="calculated" description="Azimuth of roller 39 about +X from +Y towards +Z (load zone at the top, pi/2; 0 for k &gt; rollerCount)">
      <Real declaredType="Angle"/>
    </ScalarVariable>
    <!-- 179 -->
    <ScalarVariable name="roller[40].azimuth" valueReference="3040" causality="output" variability="continuous" initial="calculated" description="Azimuth of roller 40 about +X from +Y towards +Z (load zone at the top, pi/2; 0 for k &gt; rollerCount)">
      <Real declaredType="Angle"/>
    </ScalarVariable>
    <!-- 180 -->
    <ScalarVariable name="outerRaceDefect.width" valueReference="50" causality="parameter" variability="fixed" initial="exact" description="Width W_d of the outer-race defect (Eqs. 14-18); 0 = no defect; must be smaller than rollerDiameter">
      <Real declaredType="Length" start="0" min="0"/>
    </ScalarVariable>
    <!-- 181 -->
    <ScalarVariable name="outerRaceDefect.angularPosition" valueReference="51" causality="parameter" variability="fixed" initial="exact" description="Angle phi0 where the outer-race defect zone starts, from +Y towards +Z (pi/2 = top, the load-zone centre); the zone extends towards +theta; fixed in space. The paper's 5.5 rad reads 2 pi - 5.5 = 0.783 rad here">
      <Real declaredType="Angle" start="1.5707963267948966"/>
    </ScalarVariable>
    <!-- 182 -->
    <ScalarVariable name="innerRaceDefect.width" valueReference="52" causality="parameter" variability="fixed" initial="exact" description="Width W_d of the inner-race defect; 0 = no defect; must be smaller than rollerDiameter">
      <Real declaredType="Length" start="0" min="0"/>
    </ScalarVariable>
    <!-- 183 -->
    <ScalarVariable name="innerRaceDefect.angularPosition" valueReference="53" causality="parameter" variability="fixed" initial="exact" description="Angle phi0 of the inner-race defect zone at t = 0, from +Y towards +Z; it turns with the shaft">
      <Real declaredType="Angle" start="1.5707963267948966"/>
    </ScalarVariable>
    <!-- 184 -->
    <ScalarVariable name="rollerDefect.width" valueReference="54" causality="parameter" variability="fixed" initial="exact" description="Width W_d of the defect on one roller (Eqs. 19-24); 0 = no defect; must be smaller than rollerDiameter">
      <Real declaredType="Length" start="0" min="0"/>
    </ScalarVariable>
    <!-- 185 -->
    <ScalarVariable name="rollerDefect.roller" valueReference="55" causality="parameter" variability="fixed" initial="exact" description="Which roller carries the defect, 1-based (1..rollerCount); at t = 0 the defect faces the outer race">
      <Integer start="1" min="1" max="40"/>
      <Annotations><Tool name="AxleBoxBearing"><Field type="usize"/></Tool></Annotations>
    </ScalarVariable>
    <!-- 186 -->
    <ScalarVariable name="track.source" valueReference="60" causality="parameter" variability="fixed" initial="exact" description="Where the track irregularity TI comes from: none, a generated German spectrum, the input trackIrregularity, or a measured profile in the file track.file">
      <Enumeration declaredType="TrackSource" start="1"/>
    </ScalarVariable>
    <!-- 187 -->
    <ScalarVariable name="track.seed" valueReference="61" causality="parameter" variability="fixed" initial="exact" description="Seed of the random phases of a generated track (same seed = same track at any speed)">
      <Integer start="1"/>
      <Annotations><Tool name="AxleBoxBearing"><Field type="u32"/></Tool></Annotations>
    </ScalarVariable>
    <!-- 188 -->
    <ScalarVariable name="track.wavelengthMin" valueReference="62" causality="parameter" variability="fixed" initial="exact" description="Shortest wavelength of a generated track">
      <Real declaredType="Distance" min="0.01" start="1"/>
    </ScalarVariable>
    <!-- 189 -->
    <ScalarVariable name="track.wavelengthMax" valueReference="63" causality="parameter" variability="fixed" initial="exact" description="Longest wavelength of a generated track">
      <Real declaredType="Distance" start="80"/>
    </ScalarVariable>
    <!-- 190 -->
    <ScalarVariable name="track.length" valueReference="64" causality="parameter" variability="fixed" initial="exact" description="Length of a generated track; beyond it the track repeats (it is periodic by construction)">
      <Real declaredType="Distance" start="4096"/>
    </ScalarVariable>
    <!-- 191 -->
    <ScalarVariable name="wheelRail.mode" valueReference="65" causality="parameter" variability="fixed" initial="exact" description="Wheel-rail force from the Hertz contact of Eq. 13 or from the input wheelRailForce.input">
      <Enumeration declaredType="WheelRailMode" start="1"/>
    </ScalarVariable>
    <!-- 192 -->
    <ScalarVariable name="outerRaceDefect.depth" valueReference="36" causality="calculatedParameter" variability="fixed" initial="calculated" description="Depth H = H_rb - H_o of the outer-race defect, H_x = x - sqrt(x^2 - (W_d/2)^2) (Eq. 16 corrected for the concave race, as Eq. 21); 0 if none">
      <Real declaredType="Length" displayUnit="um"/>
    </ScalarVariable>
    <!-- 193 -->
    <ScalarVariable name="outerRaceDefect.angularExtent" valueReference="37" causality="calculatedParameter" variability="fixed" initial="calculated" description="Angular extent phi_d = W_d / R_o of the outer-race defect (Eq. 17); 0 if none">
      <Real declaredType="Angle"/>
    </ScalarVariable>
    <!-- 194 -->
    <ScalarVariable name="innerRaceDefect.depth" valueReference="38" causality="calculatedParameter" variability="fixed" initial="calculated" description="Depth H = H_rb + H_i of the inner-race defect (Eq. 16 corrected for the convex race, as Eq. 22); 0 if none">
      <Real declaredType="Length" displayUnit="um"/>
    </ScalarVariable>
    <!-- 195 -->
    <ScalarVariable name="innerRaceDefect.angularExtent" valueReference="39" causality="calculatedParameter" variability="fixed" initial="calculated" description="Angular extent phi_d = W_d / R_i of the inner-race defect (Eq. 17); 0 if none">
      <Real declaredType="Angle"/>
    </ScalarVariable>
    <!-- 196 -->
    <ScalarVariable name="rollerDefect.depthOuter" valueReference="56" causality="calculatedParameter" variability="fixed" initial="calculated" description="Depth H of the roller defect against the outer race (Eq. 21); 0 if none">
      <Real declaredType="Length" displayUnit="um"/>
    </ScalarVariable>
    <!-- 197 -->
    <ScalarVariable name="rollerDefect.depthInner" valueReference="57" causality="calculatedParameter" variability="fixed" initial="calculated" description="Depth H of the roller defect against the inner race (Eq. 22); 0 if none">
      <Real declaredType="Length" displayUnit="um"/>
    </ScalarVariable>
    <!-- 198 -->
    <ScalarVariable name="rollerDefect.angularExtent" valueReference="58" causality="calculatedParameter" variability="fixed" initial="calculated" description="Angular extent phi_d = W_d / r_b of the roller defect (Eq. 23); 0 if none">
      <Real declaredType="Angle"/>
    </ScalarVariable>
    <!-- 199 -->
    <ScalarVariable name="track.standardDeviation" valueReference="66" causality="calculatedParameter" variability="fixed" initial="calculated" description="Standard deviation of the track: sqrt(sum S_v dOmega) of a generated track; of a file track, over its length between its first and last point (trapezoidal rule on the samples); 0 if none or external">
      <Real declaredType="Length"/>
    </ScalarVariable>
    <!-- 200 -->
    <ScalarVariable name="trackIrregularity" valueReference="46" causality="input" variability="continuous" description="Track irregularity TI at the wheel (rail height, positive up), used when track.source = external; |TI| &lt;= 0.1 m">
      <Real min="-0.1" max="0.1" declaredType="Length" start="0"/>
    </ScalarVariable>
    <!-- 201 -->
    <ScalarVariable name="wheelRailForce.input" valueReference="47" causality="input" variability="continuous" description="Wheel-rail normal force pushing the wheelset up, used when wheelRail.mode = external; 0..1e7 N">
      <Real min="0" max="1e+07" declaredType="Force" start="0"/>
    </ScalarVariable>
    <!-- 202 -->
    <ScalarVariable name="trackIrregularityAtWheel" valueReference="127" causality="output" variability="continuous" initial="calculated" description="Track irregularity TI under the wheel (generated, external or 0)">
      <Real declaredType="Length"/>
    </ScalarVariable>
    <!-- 203 -->
    <ScalarVariable name="vehicleSpeed" valueReference="128" causality="output" variability="continuous" initial="calculated" description="Vehicle speed V = shaftSpeed * wheelRadius">
      <Real declaredType="Velocity" displayUnit="km/h"/>
    </ScalarVariable>
    <!-- 204 -->
    <ScalarVariable name="distance" valueReference="129" causality="output" variability="continuous" initial="calculated" description="Distance travelled since initialization, the integral of V dt (where the wheel reads the generated track)">
      <Real declaredType="Distance"/>
    </ScalarVariable>
    <!-- 205 -->
    <ScalarVariable name="trackIrregularityRate" valueReference="48" causality="input" variability="continuous" description="Rate dTI/dt of trackIrregularity (track.source = external), for masters that cannot send input derivatives: trackIrregularity follows TI + rate*tau inside a step, and the bearing starts moving with the rail at this rate; an input derivative of trackIrregularity wins over it; |rate| &lt;= 10 m/s">
      <Real min="-10" max="10" declaredType="Velocity" start="0"/>
    </ScalarVariable>
    <!-- 206 -->
    <ScalarVariable name="accuracyLimitSubstep" valueReference="67" causality="calculatedParameter" variability="fixed" initial="calculated" description="Largest substep whose error stays below about 1 % (0.12 of stableSubstep, from the accuracy study); a larger substepSize is accepted with a warning at fmi2ExitInitializationMode">
      <Real declaredType="Time"/>
    </ScalarVariable>
    <!-- 207 -->
    <ScalarVariable name="sensor.bandwidth" valueReference="68" causality="parameter" variability="fixed" initial="exact" description="-3 dB bandwidth of the accelerometer on the housing (a second-order Butterworth low-pass: the usable range of an ICP accelerometer on an axle box), in [1, 1e6] Hz">
      <Real declaredType="Frequency" min="1" max="1e6" start="20000"/>
      <Annotations><Tool name="AxleBoxBearing"><Field hint="a frequency in Hz, not rad/s or kHz"/></Tool></Annotations>
    </ScalarVariable>
    <!-- 208 -->
    <ScalarVariable name="sensor.antiAliasCutoff" valueReference="69" causality="parameter" variability="fixed" initial="exact" description="-3 dB cut-off of the 4th-order Butterworth anti-alias low-pass after the accelerometer, in [1, 1e6] Hz; 10 kHz suits 25.6 kHz sampling; for a sample rate fs set 0.4 fs">
      <Real declaredType="Frequency" min="1" max="1e6" start="10000"/>
      <Annotations><Tool name="AxleBoxBearing"><Field hint="a frequency in Hz, not rad/s or kHz"/></Tool></Annotations>
    </ScalarVariable>
    <!-- 209 -->
    <ScalarVariable name="sensor.acceleration.y" valueReference="70" causality="output" variability="continuous" initial="calculated" description="Housing acceleration along Y as a sensor delivers it: outerRing.acceleration.y through the accelerometer (sensor.bandwidth) and the anti-alias filter (sensor.antiAliasCutoff), integrated at every substep; sample it at or above 2.5 antiAliasCutoff">
      <Real declaredType="Acceleration"/>
    </ScalarVariable>
    <!-- 210 -->
    <ScalarVariable name="sensor.acceleration.z" valueReference="71" causality="output" variability="continuous" initial="calculated" description="Housing acceleration along Z (positive up) as a sensor delivers it: outerRing.acceleration.z through the accelerometer and the anti-alias filter, integrated at every substep">
      <Real declaredType="Acceleration"/>
    </ScalarVariable>
    <!-- 211 -->
    <ScalarVariable name="track.sourceAsInteger" valueReference="72" causality="parameter" variability="fixed" initial="exact" description="track.source as an Integer, for importers that cannot set Enumerations (libcosim, Ecos): 1 none, 2 germanLowDisturbance, 3 germanHighDisturbance, 4 external, 5 file. The same setting: setting either sets both, reading either gives the last one set">
      <Integer min="1" max="5" start="1"/>
      <Annotations><Tool name="AxleBoxBearing"><Field sameAs="track.source"/></Tool></Annotations>
    </ScalarVariable>
    <!-- 212 -->
    <ScalarVariable name="wheelRail.modeAsInteger" valueReference="73" causality="parameter" variability="fixed" initial="exact" description="wheelRail.mode as an Integer, for importers that cannot set Enumerations (libcosim, Ecos): 1 hertz, 2 external. The same setting: setting either sets both, reading either gives the last one set">
      <Integer min="1" max="2" start="1"/>
      <Annotations><Tool name="AxleBoxBearing"><Field sameAs="wheelRail.mode"/></Tool></Annotations>
    </ScalarVariable>
    <!-- 213 -->
    <ScalarVariable name="contactDampingModelAsInteger" valueReference="74" causality="parameter" variability="fixed" initial="exact" description="contactDampingModel as an Integer, for importers that cannot set Enumerations (libcosim, Ecos): 1 constant, 2 dampingRatio. The same setting: setting either sets both, reading either gives the last one set">
      <Integer min="1" max="2" start="1"/>
      <Annotations><Tool name="AxleBoxBearing"><Field sameAs="contactDampingModel"/></Tool></Annotations>
    </ScalarVariable>
    <!-- 214 -->
    <ScalarVariable name="lubricant.viscosity" valueReference="75" causality="parameter" variability="fixed" initial="exact" description="Kinematic viscosity nu of the lubricant (of a grease: its base oil) at the operating temperature, for bearingFrictionTorque (Palmgren's viscous term); 1e-4 m2/s = 100 mm2/s (cSt), an ISO VG 100 oil at 40 C">
      <Real declaredType="KinematicViscosity" min="0" max="1e-2" start="1e-4"/>
      <Annotations><Tool name="AxleBoxBearing"><Field minExclusive="true" hint="a kinematic viscosity in m2/s: 100 mm2/s (cSt) is 1e-4"/></Tool></Annotations>
    </ScalarVariable>
    <!-- 215 -->
    <ScalarVariable name="friction.viscousFactor" valueReference="76" causality="parameter" variability="fixed" initial="exact" description="Palmgren's lubrication factor f0 of bearingFrictionTorque [-]: for cylindrical roller bearings with a cage 0.6-1 with grease (axle boxes are greased), 1.5-2.8 with oil mist, 2.2-4 in an oil bath (Harris and Kotzalas, Rolling Bearing Analysis)">
      <Real min="0" max="20" start="0.8"/>
    </ScalarVariable>
    <!-- 216 -->
    <ScalarVariable name="friction.loadFactor" valueReference="77" causality="parameter" variability="fixed" initial="exact" description="Palmgren's load factor f1 of bearingFrictionTorque [-]: 0.0002-0.0004 for radial cylindrical roller bearings with a cage (Harris and Kotzalas, Rolling Bearing Analysis)">
      <Real min="0" max="0.01" start="0.0003"/>
    </ScalarVariable>
    <!-- 217 -->
    <ScalarVariable name="bearingRadialLoad" valueReference="136" causality="output" variability="continuous" initial="calculated" description="Radial load F_r the bearing carries: the magnitude of the force the rollers exert on the inner ring (contact loads and traction), as the bearing feels it, dynamics included">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <!-- 218 -->
    <ScalarVariable name="bearingFrictionTorque" valueReference="137" causality="output" variability="continuous" initial="calculated" description="Empirical friction torque of the bearing by Palmgren's method, M = f1 F_r d_m + 1e-7 f0 (nu n)^(2/3) d_m^3 (N mm, mm, mm2/s, rpm; 160e-7 f0 d_m^3 below nu n = 2000), from bearingRadialLoad and the shaft speed; an output only (it does not act on the model, whose own traction torque is frictionTorque)">
      <Real declaredType="Torque"/>
    </ScalarVariable>
    <!-- 219 -->
    <ScalarVariable name="bearingFrictionPower" valueReference="138" causality="output" variability="continuous" initial="calculated" description="Heat the bearing's friction produces: bearingFrictionTorque times |shaftSpeed|">
      <Real declaredType="Power"/>
    </ScalarVariable>
    <!-- 220 -->
    <ScalarVariable name="wheelRail.longitudinalCreep" valueReference="78" causality="parameter" variability="fixed" initial="exact" description="The wheelset's longitudinal restraint by the rail: Kalker's linear creep force -f11 ydot/V on the inner ring's horizontal motion (Y, the direction of travel), f11 = G c^2 C11 at the current wheel-rail force; false = the paper's model (the inner ring held horizontally by the bearing only)">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- 221 -->
    <ScalarVariable name="wheelRail.railHeadRadius" valueReference="79" causality="parameter" variability="fixed" initial="exact" description="Crown radius of the rail head across the rail, for the wheel-rail contact ellipse of the longitudinal creep: 0.3 m for a 60E1 (UIC 60) rail">
      <Real declaredType="Length" min="0" max="10" start="0.3"/>
      <Annotations><Tool name="AxleBoxBearing"><Field minExclusive="true"/></Tool></Annotations>
    </ScalarVariable>
    <!-- 222 -->
    <ScalarVariable name="wheelRail.creepCoefficient" valueReference="80" causality="calculatedParameter" variability="fixed" initial="calculated" description="Kalker's longitudinal creep coefficient f11 at the static wheel load (G c^2 C11; it follows P^(2/3) in the run), used when wheelRail.longitudinalCreep is true">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <!-- 223 -->
    <ScalarVariable name="wheel.flatLength" valueReference="81" causality="parameter" variability="fixed" initial="exact" description="Length L of a flat on the wheel's tread (0 = none): fresh, a chord of length L (depth about L^2/(8R)); rounded, a worn flat of length L (depth L^2/(16R)); Hertz wheel-rail mode only. Removal limits in service are about 40-60 mm">
      <Real declaredType="Length" min="0" max="0.1" start="0"/>
    </ScalarVariable>
    <!-- 224 -->
    <ScalarVariable name="wheel.flatShape" valueReference="82" causality="parameter" variability="fixed" initial="exact" description="Profile of the wheel flat: fresh (sharp edges) or rounded (worn)">
      <Enumeration declaredType="WheelFlatShape" start="1"/>
    </ScalarVariable>
    <!-- 225 -->
    <ScalarVariable name="wheel.flatAngularPosition" valueReference="83" causality="parameter" variability="fixed" initial="exact" description="Wheel rotation angle at which the flat's centre reaches the contact (mod 2 pi); pi: after half a revolution, so the run starts on the round tread">
      <Real declaredType="Angle" start="3.141592653589793"/>
    </ScalarVariable>
    <!-- 226 -->
    <ScalarVariable name="wheel.polygonOrder" valueReference="84" causality="parameter" variability="fixed" initial="exact" description="Order n of a polygonal wheel (0 = round): the radius at the contact is R + A cos(n phi + phase), an excitation at n times the shaft frequency; high-speed wheels show orders 1-30">
      <Integer min="0" max="100" start="0"/>
      <Annotations><Tool name="AxleBoxBearing"><Field type="usize"/></Tool></Annotations>
    </ScalarVariable>
    <!-- 227 -->
    <ScalarVariable name="wheel.polygonAmplitude" valueReference="85" causality="parameter" variability="fixed" initial="exact" description="Radius amplitude A of the polygonal wheel (measured polygons: some 0.01-0.1 mm)">
      <Real declaredType="Length" min="0" max="1e-3" start="0"/>
    </ScalarVariable>
    <!-- 228 -->
    <ScalarVariable name="wheel.polygonPhase" valueReference="86" causality="parameter" variability="fixed" initial="exact" description="Phase of the polygon at the contact at t = 0">
      <Real declaredType="Angle" start="0"/>
    </ScalarVariable>
    <!-- 229 -->
    <ScalarVariable name="wheel.flatShapeAsInteger" valueReference="87" causality="parameter" variability="fixed" initial="exact" description="wheel.flatShape as an Integer, for importers that cannot set Enumerations (libcosim, Ecos): 1 fresh, 2 rounded. The same setting: setting either sets both, reading either gives the last one set">
      <Integer min="1" max="2" start="1"/>
      <Annotations><Tool name="AxleBoxBearing"><Field sameAs="wheel.flatShape"/></Tool></Annotations>
    </ScalarVariable>
    <!-- 230 -->
    <ScalarVariable name="wheel.radiusReduction" valueReference="139" causality="output" variability="continuous" initial="calculated" description="How much the wheel's flat and polygon lower the wheel at the contact now (positive: the wheel sits lower than a round one)">
      <Real declaredType="Length"/>
    </ScalarVariable>
    <!-- 231 -->
    <ScalarVariable name="wheel.flatDepth" valueReference="88" causality="calculatedParameter" variability="fixed" initial="calculated" description="Depth of the wheel flat (0 without one)">
      <Real declaredType="Length" displayUnit="um"/>
    </ScalarVariable>
    <!-- 232 -->
    <ScalarVariable name="track.file" valueReference="89" causality="parameter" variability="fixed" initial="exact" description="Measured track for track.source = file: a text/CSV file of (distance [m], vertical irregularity [m], positive up), one point per line, separated by comma, semicolon, tab or spaces; blank lines and lines starting with # are skipped, and the first other line may be a header; distances strictly increasing, at least 4 points, |TI| &lt;= 0.1 m. An absolute path, a path relative to the process's working directory, or a file:// URI. Interpolated at distance by the natural cubic spline through the points (C2: the rail's acceleration V^2 z'' has no jumps); before the first point and beyond the last the end values hold. Read when the model is built (fmi2ExitInitializationMode); a bad file is refused there with its name, line and reason">
      <String start=""/>
    </ScalarVariable>
    <!-- 233 -->
    <ScalarVariable name="track.structure" valueReference="95" causality="parameter" variability="fixed" initial="exact" description="What carries the wheel: the paper's rigid rail, or a flexible track (rail, pads, sleepers and foundation as a lumped model under the moving wheel, with the sleepers' periodic support)">
      <Enumeration declaredType="TrackStructure" start="1"/>
    </ScalarVariable>
    <!-- 234 -->
    <ScalarVariable name="track.railMassPerLength" valueReference="96" causality="parameter" variability="fixed" initial="exact" description="Rail mass per length m' (flexible track; default a 60 kg/m rail)">
      <Real quantity="MassPerLength" unit="kg/m" min="0" start="60"/>
      <Annotations><Tool name="AxleBoxBearing"><Field minExclusive="true"/></Tool></Annotations>
    </ScalarVariable>
    <!-- 235 -->
    <ScalarVariable name="track.railBendingStiffness" valueReference="97" causality="parameter" variability="fixed" initial="exact" description="Rail bending stiffness EI (flexible track; default E = 210 GPa, I = 3.217e-5 m4 of a 60 kg/m rail)">
      <Real quantity="BendingStiffness" unit="N.m2" min="0" start="6756000"/>
      <Annotations><Tool name="AxleBoxBearing"><Field minExclusive="true"/></Tool></Annotations>
    </ScalarVariable>
    <!-- 236 -->
    <ScalarVariable name="track.sleeperSpacing" valueReference="98" causality="parameter" variability="fixed" initial="exact" description="Sleeper (rail seat) spacing l_s (flexible track): the sleeper-passing frequency is V/l_s">
      <Real declaredType="Distance" min="0" max="2" start="0.6"/>
      <Annotations><Tool name="AxleBoxBearing"><Field minExclusive="true"/></Tool></Annotations>
    </ScalarVariable>
    <!-- 237 -->
    <ScalarVariable name="track.padStiffness" valueReference="99" causality="parameter" variability="fixed" initial="exact" description="Stiffness k_p of one rail pad (flexible track)">
      <Real declaredType="Stiffness" min="0" start="2.25e8"/>
      <Annotations><Tool name="AxleBoxBearing"><Field minExclusive="true"/></Tool></Annotations>
    </ScalarVariable>
    <!-- 238 -->
    <ScalarVariable name="track.padDamping" valueReference="106" causality="parameter" variability="fixed" initial="exact" description="Damping c_p of one rail pad (flexible track; default: loss factor 0.25 at 50 Hz)">
      <Real declaredType="Damping" min="0" start="179000"/>
    </ScalarVariable>
    <!-- 239 -->
    <ScalarVariable name="track.sleeperMass" valueReference="107" causality="parameter" variability="fixed" initial="exact" description="Mass m_s of a sleeper per rail (half a sleeper; flexible track)">
      <Real declaredType="Mass" min="0" start="170"/>
      <Annotations><Tool name="AxleBoxBearing"><Field minExclusive="true"/></Tool></Annotations>
    </ScalarVariable>
    <!-- 240 -->
    <ScalarVariable name="track.foundationStiffness" valueReference="108" causality="parameter" variability="fixed" initial="exact" description="Stiffness k_f of the ballast and subgrade under one rail seat (flexible track)">
      <Real declaredType="Stiffness" min="0" start="2e7"/>
      <Annotations><Tool name="AxleBoxBearing"><Field minExclusive="true"/></Tool></Annotations>
    </ScalarVariable>
    <!-- 241 -->
    <ScalarVariable name="track.foundationDamping" valueReference="109" causality="parameter" variability="fixed" initial="exact" description="Damping c_f of the ballast and subgrade under one rail seat (flexible track; default: loss factor 1 at 50 Hz)">
      <Real declaredType="Damping" min="0" start="63700"/>
    </ScalarVariable>
    <!-- 242 -->
    <ScalarVariable name="track.structureAsInteger" valueReference="116" causality="parameter" variability="fixed" initial="exact" description="track.structure as an Integer, for importers that cannot set Enumerations (libcosim, Ecos): 1 rigid, 2 flexible. The same setting: setting either sets both, reading either gives the last one set">
      <Integer min="1" max="2" start="1"/>
      <Annotations><Tool name="AxleBoxBearing"><Field sameAs="track.structure"/></Tool></Annotations>
    </ScalarVariable>
    <!-- 243 -->
    <ScalarVariable name="track.staticStiffness" valueReference="117" causality="calculatedParameter" variability="fixed" initial="calculated" description="Mean static stiffness of the flexible track under the wheel, over a sleeper bay (0 on the rigid rail)">
      <Real declaredType="Stiffness"/>
    </ScalarVariable>
    <!-- 244 -->
    <ScalarVariable name="track.stiffnessVariation" valueReference="118" causality="calculatedParameter" variability="fixed" initial="calculated" description="Relative variation (K_s - K_m)/(K_s + K_m) of the flexible track's static stiffness under the wheel between over a sleeper (K_s) and mid-span (K_m) (0 on the rigid rail)">
      <Real/>
    </ScalarVariable>
    <!-- 245 -->
    <ScalarVariable name="track.railDeflection" valueReference="145" causality="output" variability="continuous" initial="calculated" description="Deflection of the rail under the wheel, downwards from the unloaded track (0 on the rigid rail)">
      <Real declaredType="Length"/>
    </ScalarVariable>
  </ModelVariables>

  <ModelStructure>
    <Outputs>
      <Unknown index="35" dependencies=""/>
      <Unknown index="36" dependencies=""/>
      <Unknown index="37" dependencies=""/>
      <Unknown index="38" dependencies=""/>
      <Unknown index="39" dependencies="31 33"/>
      <Unknown index="40" dependencies="30 32 34"/>
      <Unknown index="41" dependencies=""/>
      <Unknown index="42" dependencies=""/>
      <Unknown index="43" dependencies=""/>
      <Unknown index="44" dependencies=""/>
      <Unknown index="45" dependencies="29"/>
      <Unknown index="46" dependencies="29 200 201"/>
      <Unknown index="47" dependencies="200 201"/>
      <Unknown index="48" dependencies="31 33"/>
      <Unknown index="49" dependencies="32 34"/>
      <Unknown index="50" dependencies=""/>
      <Unknown index="51" dependencies="29"/>
      <Unknown index="52" dependencies=""/>
      <Unknown index="53" dependencies="200 201"/>
      <Unknown index="54" dependencies="29"/>
      <Unknown index="55" dependencies="29"/>
      <Unknown index="56" dependencies="29"/>
      <Unknown index="57" dependencies="29"/>
      <Unknown index="58" dependencies="29"/>
      <Unknown index="59" dependencies="29"/>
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
      <Unknown index="78" dependencies=""/>
      <Unknown index="79" dependencies=""/>
      <Unknown index="80" dependencies=""/>
      <Unknown index="81" dependencies=""/>
      <Unknown index="82" dependencies=""/>
      <Unknown index="83" dependencies=""/>
      <Unknown index="84" dependencies=""/>
      <Unknown index="85" dependencies=""/>
      <Unknown index="86" dependencies=""/>
      <Unknown index="87" dependencies=""/>
      <Unknown index="88" dependencies=""/>
      <Unknown index="89" dependencies=""/>
      <Unknown index="90" dependencies=""/>
      <Unknown index="91" dependencies=""/>
      <Unknown index="92" dependencies=""/>
      <Unknown index="93" dependencies=""/>
      <Unknown index="94" dependencies=""/>
      <Unknown index="95" dependencies=""/>
      <Unknown index="96" dependencies=""/>
      <Unknown index="97" dependencies=""/>
      <Unknown index="98" dependencies=""/>
      <Unknown index="99" dependencies=""/>
      <Unknown index="100" dependencies=""/>
      <Unknown index="101" dependencies=""/>
      <Unknown index="102" dependencies=""/>
      <Unknown index="103" dependencies=""/>
      <Unknown index="104" dependencies=""/>
      <Unknown index="105" dependencies=""/>
      <Unknown index="106" dependencies=""/>
      <Unknown index="107" dependencies=""/>
      <Unknown index="108" dependencies=""/>
      <Unknown index="109" dependencies=""/>
      <Unknown index="110" dependencies=""/>
      <Unknown index="111" dependencies=""/>
      <Unknown index="112" dependencies=""/>
      <Unknown index="113" dependencies=""/>
      <Unknown index="114" dependencies=""/>
      <Unknown index="115" dependencies=""/>
      <Unknown index="116" dependencies=""/>
      <Unknown index="117" dependencies=""/>
      <Unknown index="118" dependencies=""/>
      <Unknown index="119" dependencies=""/>
      <Unknown index="120" dependencies=""/>
      <Unknown index="121" dependencies=""/>
      <Unknown index="122" dependencies=""/>
      <Unknown index="123" dependencies=""/>
      <Unknown index="124" dependencies=""/>
      <Unknown index="125" dependencies=""/>
      <Unknown index="126" dependencies=""/>
      <Unknown index="127" dependencies=""/>
      <Unknown index="128" dependencies=""/>
      <Unknown index="129" dependencies=""/>
      <Unknown index="130" dependencies=""/>
      <Unknown index="131" dependencies=""/>
      <Unknown index="132" dependencies=""/>
      <Unknown index="133" dependencies=""/>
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
      <Unknown index="202" dependencies="200"/>
      <Unknown index="203" dependencies="29"/>
      <Unknown index="204" dependencies=""/>
      <Unknown index="209" dependencies=""/>
      <Unknown index="210" dependencies=""/>
      <Unknown index="217" dependencies="29"/>
      <Unknown index="218" dependencies="29"/>
      <Unknown index="219" dependencies="29"/>
      <Unknown index="230" dependencies=""/>
      <Unknown index="245" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="23"/>
      <Unknown index="24"/>
      <Unknown index="25"/>
      <Unknown index="26"/>
      <Unknown index="27"/>
      <Unknown index="28"/>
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
      <Unknown index="78"/>
      <Unknown index="79"/>
      <Unknown index="80"/>
      <Unknown index="81"/>
      <Unknown index="82"/>
      <Unknown index="83"/>
      <Unknown index="84"/>
      <Unknown index="85"/>
      <Unknown index="86"/>
      <Unknown index="87"/>
      <Unknown index="88"/>
      <Unknown index="89"/>
      <Unknown index="90"/>
      <Unknown index="91"/>
      <Unknown index="92"/>
      <Unknown index="93"/>
      <Unknown index="94"/>
      <Unknown index="95"/>
      <Unknown index="96"/>
      <Unknown index="97"/>
      <Unknown index="98"/>
      <Unknown index="99"/>
      <Unknown index="100"/>
      <Unknown index="101"/>
      <Unknown index="102"/>
      <Unknown index="103"/>
      <Unknown index="104"/>
      <Unknown index="105"/>
      <Unknown index="106"/>
      <Unknown index="107"/>
      <Unknown index="108"/>
      <Unknown index="109"/>
      <Unknown index="110"/>
      <Unknown index="111"/>
      <Unknown index="112"/>
      <Unknown index="113"/>
      <Unknown index="114"/>
      <Unknown index="115"/>
      <Unknown index="116"/>
      <Unknown index="117"/>
      <Unknown index="118"/>
      <Unknown index="119"/>
      <Unknown index="120"/>
      <Unknown index="121"/>
      <Unknown index="122"/>
      <Unknown index="123"/>
      <Unknown index="124"/>
      <Unknown index="125"/>
      <Unknown index="126"/>
      <Unknown index="127"/>
      <Unknown index="128"/>
      <Unknown index="129"/>
      <Unknown index="130"/>
      <Unknown index="131"/>
      <Unknown index="132"/>
      <Unknown index="133"/>
      <Unknown index="134"/>
      <Unknown index="135"/>
      <Unknown index="136"/>
      <Unknown index="137"/>
      <Unknown index="138"/>
      <Unknown index="139"/>
      <Unknown index="140"/>
      <Unknown index="141"/>
      <Unknown index="142"/>
      <Unknown index="143"/>
      <Unknown index="144"/>
      <Unknown index="145"/>
      <Unknown index="146"/>
      <Unknown index="147"/>
      <Unknown index="148"/>
      <Unknown index="149"/>
      <Unknown index="150"/>
      <Unknown index="151"/>
      <Unknown index="152"/>
      <Unknown index="153"/>
      <Unknown index="154"/>
      <Unknown index="155"/>
      <Unknown index="156"/>
      <Unknown index="157"/>
      <Unknown index="158"/>
      <Unknown index="159"/>
      <Unknown index="160"/>
      <Unknown index="161"/>
      <Unknown index="162"/>
      <Unknown index="163"/>
      <Unknown index="164"/>
      <Unknown index="165"/>
      <Unknown index="166"/>
      <Unknown index="167"/>
      <Unknown index="168"/>
      <Unknown index="169"/>
      <Unknown index="170"/>
      <Unknown index="171"/>
      <Unknown index="172"/>
      <Unknown index="173"/>
      <Unknown index="174"/>
      <Unknown index="175"/>
      <Unknown index="176"/>
      <Unknown index="177"/>
      <Unknown index="178"/>
      <Unknown index="179"/>
      <Unknown index="192"/>
      <Unknown index="193"/>
      <Unknown index="194"/>
      <Unknown index="195"/>
      <Unknown index="196"/>
      <Unknown index="197"/>
      <Unknown index="198"/>
      <Unknown index="199"/>
      <Unknown index="202"/>
      <Unknown index="203"/>
      <Unknown index="204"/>
      <Unknown index="206"/>
      <Unknown index="209"/>
      <Unknown index="210"/>
      <Unknown index="217"/>
      <Unknown index="218"/>
      <Unknown index="219"/>
      <Unknown index="222"/>
      <Unknown index="230"/>
      <Unknown index="231"/>
      <Unknown index="243"/>
      <Unknown index="244"/>
      <Unknown index="245"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
