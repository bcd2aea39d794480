//! Generates `documentation/index.html` from the model description, so the page always lists
//! exactly the variables the FMU declares. Every piece of text taken from the XML goes through
//! [`escape`] once, at the point where it is written. The validation table (already HTML, from
//! [`crate::markdown`]) and the validation figures are optional sections after the model.

use std::fmt::Write;

use quick_xml::escape::escape;

use crate::figures::Figure;
use model_description::ModelDescription;

/// Frames and conventions of the model. Hand-written: the XML cannot say this.
const CONVENTIONS: &str = r#"<h2>The model</h2>
<p>A Gupta-type dynamic model of the cylindrical roller bearing of a high-speed-train axle box
after the paper <i>Vibration Analysis of Axle Box Bearing Considering the Coupling Effects of
Local Defects and Track Irregularities</i> (equation numbers below are the paper's):</p>
<ul>
  <li>Bodies: outer ring + housing (y, z) on a support spring&ndash;damper (Eq. 26); inner ring +
      half wheelset (y, z), rotation prescribed by the input <code>shaftSpeed</code> (Eq. 27);
      <code>rollerCount</code> free rollers, each with radial position, orbital angle and spin
      (Eqs. 28&ndash;29) in polar coordinates about the outer-ring centre, in the frame that moves
      with the housing (Gupta's formulation; the inertial force &minus;m<sub>b</sub>q&uml;<sub>o</sub>
      enters Eq. 28), so the results do not depend on where the bearing sits. No cage:
      neighbouring rollers touch through a Hertz line contact.</li>
  <li>Roller&ndash;race contacts: Hertz line contact Q = K<sub>c</sub>&delta;<sup>10/9</sup>
      (Eq. 2, K<sub>c</sub> from Palmgren's law scaled by E/(1&minus;&nu;&sup2;), overridable),
      damping clamped so a contact never pulls (Eq. 4), traction
      k(v) = (&minus;0.04 + 0.05v)e<sup>&minus;0.86v</sup> + 0.04 on the slip (Eqs. 3, 5, 6).
      The radial clearance d<sub>ro</sub> &minus; d<sub>ri</sub> &minus; 2d<sub>b</sub> follows
      from the diameters (0 for the paper's Table 1; negative is a preload).</li>
  <li>Wheel&ndash;rail force P = [P0<sup>2/3</sup> + (TI &minus; z<sub>r</sub>)/G]<sup>3/2</sup>
      (Eq. 13), G from the wheel radius (Zhai), P0 by static consistency; P = 0 when the contact
      is lost, flagged by <code>wheelRailContactLost</code> and a warning. Or the input
      <code>wheelRailForce.input</code> (<code>wheelRail.mode</code> = external).</li>
  <li>Local defects on the outer race, the inner race and one roller (Eqs. 14&ndash;24): a
      deflection reduction H&middot;sin(&pi;&phi;/&phi;<sub>d</sub>) inside the defect zone;
      any combination at once.</li>
  <li>Track irregularity TI: none, generated in space from the German high-speed spectrum (low or
      high disturbance, Eq. 25, seeded, periodic beyond <code>track.length</code>) and read at
      the distance travelled, or the input <code>trackIrregularity</code>.</li>
  <li>Start: the quasi-static equilibrium (ring offsets, roller radial positions and loads) with
      the rollers at their kinematic speeds, at the frame inputs, the bearing moving and
      accelerating with the rail at t = 0, so a run starts without a start-up transient. Inputs
      set at the start time before the first step settle the bearing again.
      Integration: classical RK4 with the fixed substep <code>substepSize</code> (1 &micro;s);
      each communication step is a whole number of substeps, the last one possibly shorter.</li>
  <li>Inputs inside a step (<code>canInterpolateInputs="true"</code>): each continuous input
      follows u<sub>n</sub> + u&#775;<sub>n</sub>&tau; + &uuml;<sub>n</sub>&tau;&sup2;/2 with the
      derivatives of <code>fmi2SetRealInputDerivatives</code> (orders 1 and 2, for that step
      only); without them <code>frameVelocity.y/z</code> and <code>trackIrregularityRate</code>
      are the rates of <code>frameDisplacement.y/z</code> and <code>trackIrregularity</code>, with
      a second derivative estimated from the rate's change over the previous step. After a step
      each input holds its value at the step's end.</li>
</ul>
<h2>Frames and conventions</h2>
<ul>
  <li>Axes: <b>X</b> is the shaft (axle) axis, <b>Y</b> is horizontal, <b>Z</b> is vertical and
      points up; gravity acts along &minus;Z. <code>shaftSpeed</code> &gt; 0 turns +Y towards
      +Z.</li>
  <li>Azimuth &theta; is measured in the Y&ndash;Z plane from +Y towards +Z, so the load zone of an
      axle box (the wheel pushes the inner ring up, the car body presses the housing down) is at
      the top, &theta; &asymp; &pi;/2. Roller j starts at
      <code>firstRollerAzimuth</code> + 2&pi;(j&minus;1)/<code>rollerCount</code>. A race defect
      zone starts at its <code>angularPosition</code> and extends towards +&theta; (the paper's
      &phi;0 = 5.5 rad is 2&pi; &minus; 5.5 = 0.783 rad in this convention).</li>
  <li>Ring displacements are absolute, from the FMU's origin (where the support's frame sits at
      zero <code>frameDisplacement</code>); roller azimuths are about the outer-ring centre; velocities and
      accelerations are those of the ring centres; accelerations come from the equations of motion
      at the communication point, not from differences.</li>
  <li>Forces: <code>wheelRailForce</code> pushes the wheelset up; <code>supportForce</code> is
      the force of the support spring&ndash;damper on the housing (the frame, i.e. the bogie,
      receives the opposite); roller loads are normal contact forces (&ge; 0);
      <code>frictionTorque</code> is the torque about +X the shaft drive supplies against the
      roller traction.</li>
  <li>The outer ring and the housing form one rigid body carried by a support spring&ndash;damper
      attached to a frame whose motion is an input of the FMU.</li>
  <li>Units: SI (m, s, N, rad) inside the FMU and on the FMI interface; the display units listed
      below (mm, rpm, km/h, kN, &hellip;) are declared in the XML for tools to show.</li>
</ul>
"#;

const FMPY_SNIPPET: &str = "from fmpy import simulate_fmu\n\
r = simulate_fmu('AxleBoxBearing.fmu', stop_time=0.1, output=['outerRing.acceleration.z'])\n\
print(r['time'][-1], r['outerRing.acceleration.z'][-1])";

/// The whole HTML page for `model`, with a "Validation" section when `validation` (HTML) is
/// given and a "Validation figures" section when `figures` is not empty.
pub fn render(model: &ModelDescription, validation: Option<&str>, figures: &[Figure]) -> String {
    let mut html = String::new();
    // Writing into a String cannot fail, so the `fmt::Result`s below are ignored with `let _`.
    let title = escape(model.model_name.as_str());
    let _ = write!(
        html,
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n\
         <title>{title}</title>\n<style>\n\
         body {{ font-family: sans-serif; max-width: 75em; margin: 1em auto; padding: 0 1em; }}\n\
         table {{ border-collapse: collapse; }}\n\
         th, td {{ border: 1px solid #bbb; padding: 0.2em 0.5em; text-align: left; vertical-align: top; }}\n\
         th {{ background: #eee; }}\n\
         code, pre {{ background: #f6f6f6; }}\n\
         figure {{ margin: 1em 0; }}\n\
         figure img {{ max-width: 100%; height: auto; }}\n\
         </style>\n</head>\n<body>\n<h1>{title}</h1>\n"
    );
    let _ = writeln!(html, "<p>{}</p>", escape(model.description.as_str()));

    html.push_str("<table class=\"header\">\n");
    for (label, value) in [
        ("GUID", &model.guid),
        ("Version", &model.version),
        ("FMI version", &model.fmi_version),
        ("Model identifier", &model.model_identifier),
        ("Generation tool", &model.generation_tool),
    ] {
        let _ = writeln!(
            html,
            "<tr><th>{label}</th><td><code>{}</code></td></tr>",
            escape(value.as_str())
        );
    }
    if !model.default_experiment.is_empty() {
        let experiment: Vec<String> = model
            .default_experiment
            .iter()
            .map(|(key, value)| format!("{key}={value}"))
            .collect();
        let _ = writeln!(
            html,
            "<tr><th>Default experiment</th><td><code>{}</code></td></tr>",
            escape(experiment.join(", "))
        );
    }
    html.push_str("</table>\n");

    html.push_str(CONVENTIONS);
    if let Some(validation) = validation {
        html.push_str("<h2>Validation</h2>\n");
        html.push_str(validation);
    }
    write_figures(&mut html, figures);
    write_variables(&mut html, model);
    write_units(&mut html, model);
    write_log_categories(&mut html, model);

    let _ = write!(
        html,
        "<h2>Using the FMU from Python (fmpy)</h2>\n<pre><code>{}</code></pre>\n</body>\n</html>\n",
        escape(FMPY_SNIPPET)
    );
    html
}

fn write_figures(html: &mut String, figures: &[Figure]) {
    if figures.is_empty() {
        return;
    }
    html.push_str("<h2>Validation figures</h2>\n");
    for figure in figures {
        let name = escape(figure.name.as_str());
        let caption = escape(figure.caption.as_str());
        let _ = writeln!(
            html,
            "<figure>\n<img src=\"{name}\" alt=\"{caption}\">\n<figcaption>{caption}</figcaption>\n</figure>"
        );
    }
}

fn write_variables(html: &mut String, model: &ModelDescription) {
    let _ = writeln!(
        html,
        "<h2>Variables ({})</h2>\n<table class=\"variables\">\n<tr><th>Name</th>\
         <th>Value reference</th><th>Causality</th><th>Variability</th><th>Initial</th><th>Type</th><th>Unit</th>\
         <th>Display unit</th><th>Start</th><th>Description</th></tr>",
        model.variables.len()
    );
    for variable in &model.variables {
        html.push_str("<tr>");
        let _ = write!(
            html,
            "<td><code>{}</code></td>",
            escape(variable.name.as_str())
        );
        for cell in [
            &variable.value_reference,
            &variable.causality,
            &variable.variability,
            &variable.initial,
            &variable.type_name,
            &variable.unit,
            &variable.display_unit,
            &variable.start,
            &variable.description,
        ] {
            let _ = write!(html, "<td>{}</td>", escape(cell.as_str()));
        }
        html.push_str("</tr>\n");
    }
    html.push_str("</table>\n");
}

fn write_units(html: &mut String, model: &ModelDescription) {
    if model.units.is_empty() {
        return;
    }
    html.push_str(
        "<h2>Units</h2>\n<p>display value = factor &times; SI value + offset</p>\n\
         <table class=\"units\">\n<tr><th>SI unit</th><th>Display unit</th><th>Factor</th>\
         <th>Offset</th></tr>\n",
    );
    for unit in &model.units {
        let name = escape(unit.name.as_str());
        if unit.display_units.is_empty() {
            let _ = writeln!(html, "<tr><td>{name}</td><td></td><td></td><td></td></tr>");
        }
        for display in &unit.display_units {
            let _ = writeln!(
                html,
                "<tr><td>{name}</td><td>{}</td><td>{}</td><td>{}</td></tr>",
                escape(display.name.as_str()),
                escape(display.factor.as_str()),
                escape(display.offset.as_str())
            );
        }
    }
    html.push_str("</table>\n");
}

fn write_log_categories(html: &mut String, model: &ModelDescription) {
    if model.log_categories.is_empty() {
        return;
    }
    html.push_str("<h2>Log categories</h2>\n<ul>\n");
    for (name, description) in &model.log_categories {
        let _ = writeln!(
            html,
            "<li><code>{}</code>: {}</li>",
            escape(name.as_str()),
            escape(description.as_str())
        );
    }
    html.push_str("</ul>\n");
}

#[cfg(test)]
mod tests {
    use super::*;
    use model_description::{parse, sample::SAMPLE};

    #[test]
    fn every_variable_is_listed_once_with_its_unit() {
        let model = parse(SAMPLE).unwrap();
        let html = render(&model, None, &[]);
        let rows: Vec<&str> = html
            .lines()
            .filter(|line| line.starts_with("<tr><td><code>"))
            .collect();
        assert_eq!(rows.len(), model.variables.len());
        for (row, variable) in rows.iter().zip(&model.variables) {
            let name = escape(variable.name.as_str());
            assert!(row.contains(&format!("<code>{name}</code>")), "{row}");
            assert!(
                row.contains(&format!("<td>{}</td>", variable.unit)),
                "{row}"
            );
        }
        assert!(html.contains("<td>mm</td>"), "declaredType display unit");
    }

    #[test]
    fn text_from_the_xml_is_escaped() {
        let html = render(&parse(SAMPLE).unwrap(), None, &[]);
        assert!(html.contains("A &lt;small&gt; &amp; simple model"));
        assert!(html.contains("<code>x&lt;y</code>"));
        assert!(html.contains("Radial clearance &quot;P_d&quot;"));
        assert!(!html.contains("x<y"));
    }

    #[test]
    fn page_carries_header_conventions_and_snippet() {
        let html = render(&parse(SAMPLE).unwrap(), None, &[]);
        for needle in [
            "<code>{0000}</code>",
            "<code>1.2</code>",
            "Frames and conventions",
            "simulate_fmu(&apos;AxleBoxBearing.fmu&apos;",
        ] {
            assert!(html.contains(needle), "{needle}");
        }
    }

    #[test]
    fn without_validation_or_figures_the_page_has_neither_section() {
        let html = render(&parse(SAMPLE).unwrap(), None, &[]);
        assert!(!html.contains("<h2>Validation"), "{html}");
        assert!(!html.contains("<img"), "{html}");
    }

    #[test]
    fn validation_and_figures_get_their_sections_with_escaped_captions() {
        let figures = [Figure {
            name: "b.png".into(),
            caption: "f_o at 194.5 Hz & \"more\" <here>".into(),
            bytes: Vec::new(),
        }];
        let validation = crate::markdown::to_html("| a |\n|---|\n| 1 |\n").unwrap();
        let html = render(&parse(SAMPLE).unwrap(), Some(&validation), &figures);
        let caption = "f_o at 194.5 Hz &amp; &quot;more&quot; &lt;here&gt;";
        for needle in [
            "<h2>Validation</h2>\n<table class=\"validation\">\n<tr><th>a</th></tr>\n",
            "<h2>Validation figures</h2>\n",
            &format!("<img src=\"b.png\" alt=\"{caption}\">"),
            &format!("<figcaption>{caption}</figcaption>"),
        ] {
            assert!(html.contains(needle), "{needle}");
        }
        assert!(html.find("<h2>Validation</h2>") < html.find("<h2>Variables"));
    }
}
