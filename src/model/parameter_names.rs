//! [`Parameter`]: the names of the parameters that the model's refusals carry. A module of its
//! own, so that error.rs, which names them, and parameters.rs, which refuses with them, do not
//! depend on each other.

/// The parameters, one per field of [`Parameters`](super::parameters::Parameters), as the model
/// names them in its refusals
/// ([`ModelError::InvalidParameter`](super::error::ModelError::InvalidParameter)). The FMI layer
/// maps each to its FMI variable.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Parameter {
    RollerCount,
    RollerDiameter,
    RollerLength,
    InnerRacewayDiameter,
    OuterRacewayDiameter,
    RollerMass,
    InnerRingMass,
    OuterRingMass,
    YoungsModulus,
    PoissonRatio,
    ContactDamping,
    ContactDampingModel,
    ContactDampingRatio,
    SupportStiffness,
    SupportDamping,
    WheelRadius,
    SubstepSize,
    ContactStiffnessOverride,
    WheelRailConstantOverride,
    StaticWheelLoadOverride,
    TractionEnabled,
    FirstRollerAzimuth,
    OuterRaceDefectWidth,
    OuterRaceDefectPosition,
    InnerRaceDefectWidth,
    InnerRaceDefectPosition,
    RollerDefectWidth,
    RollerDefectRoller,
    TrackSource,
    TrackSeed,
    TrackWavelengthMin,
    TrackWavelengthMax,
    TrackLength,
    WheelRailMode,
    SensorBandwidth,
    SensorAntiAliasCutoff,
}

impl Parameter {
    /// What the parameter is, in words (with the paper's symbol where it has one).
    pub fn describe(self) -> &'static str {
        use Parameter as P;
        match self {
            P::RollerCount => "roller count N_b",
            P::RollerDiameter => "roller diameter d_b",
            P::RollerLength => "roller length l",
            P::InnerRacewayDiameter => "inner raceway diameter d_ri",
            P::OuterRacewayDiameter => "outer raceway diameter d_ro",
            P::RollerMass => "roller mass m_b",
            P::InnerRingMass => "inner ring and wheelset mass m_i",
            P::OuterRingMass => "outer ring and housing mass m_o",
            P::YoungsModulus => "Young's modulus E",
            P::PoissonRatio => "Poisson's ratio",
            P::ContactDamping => "contact damping c_rr",
            P::ContactDampingModel => "contact damping model",
            P::ContactDampingRatio => "contact damping ratio",
            P::SupportStiffness => "support stiffness k_o",
            P::SupportDamping => "support damping c_o",
            P::WheelRadius => "wheel radius",
            P::SubstepSize => "RK4 substep size",
            P::ContactStiffnessOverride => "contact stiffness override",
            P::WheelRailConstantOverride => "wheel-rail constant override",
            P::StaticWheelLoadOverride => "static wheel load override",
            P::TractionEnabled => "traction switch",
            P::FirstRollerAzimuth => "first roller's azimuth",
            P::OuterRaceDefectWidth => "outer-race defect width",
            P::OuterRaceDefectPosition => "outer-race defect position",
            P::InnerRaceDefectWidth => "inner-race defect width",
            P::InnerRaceDefectPosition => "inner-race defect position",
            P::RollerDefectWidth => "roller defect width",
            P::RollerDefectRoller => "defective roller's number",
            P::TrackSource => "track source",
            P::TrackSeed => "track seed",
            P::TrackWavelengthMin => "track's shortest wavelength",
            P::TrackWavelengthMax => "track's longest wavelength",
            P::TrackLength => "track length",
            P::WheelRailMode => "wheel-rail mode",
            P::SensorBandwidth => "accelerometer bandwidth",
            P::SensorAntiAliasCutoff => "anti-alias filter cut-off",
        }
    }
}

impl std::fmt::Display for Parameter {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.describe())
    }
}
