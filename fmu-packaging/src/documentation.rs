//! Generates `documentation/index.html` from the model description, so the page always lists
//! exactly the variables the FMU declares. Every piece of text taken from the XML goes through
//! [`escape`] once, at the point where it is written.

use std::fmt::Write;

use quick_xml::escape::escape;

use crate::model_description::ModelDescription;

/// Frames and conventions of the model. Hand-written: the XML cannot say this.
const CONVENTIONS: &str = r#"<h2>Frames and conventions</h2>
<ul>
  <li>Axes: <b>X</b> is the shaft (axle) axis, <b>Y</b> is horizontal, <b>Z</b> is vertical and
      points up; gravity acts along &minus;Z.</li>
  <li>Azimuth &theta; is measured in the Y&ndash;Z plane from +Y towards +Z, so the load zone of an
      axle box (load from the car body pressing down on the outer ring) is at the top,
      &theta; &asymp; &pi;/2.</li>
  <li>The outer ring and the housing form one rigid body carried by a support spring&ndash;damper
      attached to a frame whose motion is an input of the FMU.</li>
  <li>The inner ring and the half wheelset form one rigid body whose rotation about X is
      prescribed.</li>
  <li>Units: SI (m, s, N, rad) inside the FMU and on the FMI interface; the display units listed
      below (mm, rpm, km/h, kN, &hellip;) are declared in the XML for tools to show.</li>
</ul>
"#;

const FMPY_SNIPPET: &str = "from fmpy import simulate_fmu\n\
r = simulate_fmu('AxleBoxBearing.fmu', stop_time=0.1, output=['outerRing.acceleration.z'])\n\
print(r['time'][-1], r['outerRing.acceleration.z'][-1])";

/// The whole HTML page for `model`.
pub fn render(model: &ModelDescription) -> String {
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
    use crate::model_description::{parse, tests::SAMPLE};

    #[test]
    fn every_variable_is_listed_once_with_its_unit() {
        let model = parse(SAMPLE).unwrap();
        let html = render(&model);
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
        let html = render(&parse(SAMPLE).unwrap());
        assert!(html.contains("A &lt;small&gt; &amp; simple model"));
        assert!(html.contains("<code>x&lt;y</code>"));
        assert!(html.contains("Radial clearance &quot;P_d&quot;"));
        assert!(!html.contains("x<y"));
    }

    #[test]
    fn page_carries_header_conventions_and_snippet() {
        let html = render(&parse(SAMPLE).unwrap());
        for needle in [
            "<code>{0000}</code>",
            "<code>1.2</code>",
            "Frames and conventions",
            "simulate_fmu(&apos;AxleBoxBearing.fmu&apos;",
        ] {
            assert!(html.contains(needle), "{needle}");
        }
    }
}
