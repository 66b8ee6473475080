//! Human-readable documentation generated from a scene's variable layout: the docs' variable
//! table and the FMU's `documentation/index.html`.

use crate::decimal::Decimal;
use crate::description::Description;
use crate::model::layout::{Layout, Variable};
use crate::model::variables::{BaseType, Causality};
use crate::physics::EffectKind;
use crate::physics::effects::Accepts;

fn kind(v: &Variable) -> String {
    let causality = match v.causality {
        Causality::Parameter => "parameter",
        Causality::Input => "input",
        Causality::Output => "output",
        Causality::CalculatedParameter => "calculated parameter",
    };
    let base = v.base.element();
    format!("{causality} ({base})")
}

fn start(v: &Variable) -> String {
    match (v.base, v.start) {
        (_, None) => "calculated".to_string(),
        (BaseType::Boolean, Some(s)) => (if s != 0.0 { "true" } else { "false" }).to_string(),
        (BaseType::Enumeration, Some(s)) => {
            crate::solver::MethodKind::from_value(s as i64).map_or_else(|| format!("{s}"), |m| m.name().to_string())
        }
        (_, Some(s)) => format!("{s}"),
    }
}

fn unit(v: &Variable) -> &'static str {
    v.unit.map_or("", |u| u.symbol())
}

/// The variable table of `layout` as Markdown, for the docs (a test keeps docs/fmi.md's copy
/// of the default scene's table equal).
pub fn variable_table_markdown(layout: &Layout) -> String {
    let mut out =
        String::from("| name | value reference | kind | unit | start | description |\n|---|---|---|---|---|---|\n");
    for (vr, v) in layout.variables.iter().enumerate() {
        out += &format!("| `{}` | {vr} | {} | {} | {} | {} |\n", v.name, kind(v), unit(v), start(v), v.description);
    }
    for p in layout.parcel_templates() {
        out += &format!(
            "| `{}` | {} | {} | {} | {} | {} |\n",
            p.name(),
            p.references(),
            kind(p.variable),
            unit(p.variable),
            start(p.variable),
            p.variable.description.replace('#', "i")
        );
    }
    out
}

/// The scene keys of every effect as a Markdown table, from what each effect declares of
/// itself (a test keeps docs/physics.md's copy equal).
pub fn effect_table_markdown() -> String {
    let mut out = String::from("| table | keys | force | variables |\n|---|---|---|---|\n");
    for kind in EffectKind::ALL {
        let spec = kind.spec();
        let mut keys: Vec<String> = spec
            .parameters
            .iter()
            .map(|p| {
                let accepts = match p.accepts {
                    Accepts::Finite => "",
                    Accepts::NonNegative => " >= 0",
                };
                let (value, default) = if p.components == 3 {
                    let d = p.default.map(|x| Decimal(x).to_string());
                    (" `[x, y, z]`", format!("[{}, {}, {}]", d[0], d[1], d[2]))
                } else {
                    ("", Decimal(p.default[0]).to_string())
                };
                format!("`{}`{value}{accepts} \\[{}\\], default `{default}`", p.key, p.unit)
            })
            .collect();
        let mut variables: Vec<String> = spec
            .parameters
            .iter()
            .map(
                |p| if p.components == 3 { format!("`{}.x\\|y\\|z`", p.variable) } else { format!("`{}`", p.variable) },
            )
            .collect();
        if spec.switch.is_some() {
            keys.push("`enabled` true/false (absent: always acts)".to_string());
            variables.push(format!("`{}.enabled` if `enabled` is given", spec.key));
        }
        if spec.uses_fluid_acceleration {
            variables.push("inputs `fluid.acceleration.x\\|y\\|z`".to_string());
        }
        let keys = if keys.is_empty() { "no keys".to_string() } else { keys.join("; ") };
        let needs = spec.needs.map_or(String::new(), |n| format!("; needs `[effects.{n}]`"));
        out += &format!(
            "| `[effects.{}]` | {keys} | {}: `{}`{needs} | {} |\n",
            spec.key,
            spec.title,
            spec.formula,
            variables.join(", ")
        );
    }
    out
}

fn escape(text: &str) -> String {
    text.replace('&', "&amp;").replace('<', "&lt;").replace('>', "&gt;")
}

/// `documentation/index.html` of the FMU of `layout`: what it computes, its variables and its
/// solver.
pub fn index_html(layout: &Layout, description: &Description) -> String {
    let mut rows = String::new();
    for (vr, v) in layout.variables.iter().enumerate() {
        rows += &format!(
            "<tr><td><code>{}</code></td><td>{vr}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>\n",
            escape(&v.name),
            kind(v),
            escape(unit(v)),
            start(v),
            escape(&v.description)
        );
    }
    for p in layout.parcel_templates() {
        rows += &format!(
            "<tr><td><code>{}</code></td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>\n",
            escape(&p.name()),
            p.references(),
            kind(p.variable),
            escape(unit(p.variable)),
            start(p.variable),
            escape(&p.variable.description.replace('#', "i"))
        );
    }
    format!(
        r#"<!DOCTYPE html>
<html lang="en">
<head><meta charset="utf-8"><title>{name} FMU</title>
<style>body{{font-family:sans-serif;max-width:60em;margin:2em auto}}table{{border-collapse:collapse}}td,th{{border:1px solid #999;padding:2px 6px}}</style>
</head>
<body>
<h1>{name}</h1>
<p>FMI 2.0 Co-Simulation FMU (GUID <code>{guid}</code>), version {version}, built from a scene
(<code>resources/scene.toml</code>): {summary}.</p>
<h2>Physics</h2>
<p>With the slip velocity w = v &minus; u<sub>f</sub> and Re = &rho;<sub>f</sub>&middot;|w|&middot;2r/&mu;<sub>f</sub>,
the drag force is F = &minus;6&pi;&middot;&mu;<sub>f</sub>&middot;r&middot;(1 + 0.15&middot;Re<sup>0.687</sup>)&middot;w,
which equals &minus;&frac12;&middot;C<sub>d</sub>&middot;&rho;<sub>f</sub>&middot;&pi;r&sup2;&middot;|w|&middot;w with
C<sub>d</sub> = 24/Re&middot;(1 + 0.15&middot;Re<sup>0.687</sup>). The particle obeys dx/dt = v, m&middot;dv/dt = F + body forces.</p>
<p>Defaults follow LAMMPS: the fluid is at rest and only drag acts. Every other effect acts only where
the scene declares it: gravity (m&middot;g), buoyancy (&minus;&rho;<sub>f</sub>&middot;V&middot;g, with gravity),
the pressure-gradient force and added mass; where the scene declares a switch, the effect acts while
<code>gravity.enabled</code> (<code>buoyancy.enabled</code>) is true. The fluid density and viscosity are held constant over each communication step, and so is
the fluid velocity unless the master gives its first time derivatives (fmi2SetRealInputDerivatives;
<code>canInterpolateInputs</code>): then it varies linearly over the step. Setting a velocity value clears its
derivative.</p>
<p>Invalid values (r, &rho;<sub>p</sub>, &rho;<sub>f</sub> or &mu;<sub>f</sub> &le; 0, any NaN or infinity) are refused with
fmi2Error and a log message naming the variable and the value.</p>
<h2>Solver</h2>
<p><code>solver.method</code> chooses the integrator (items of the enumeration <code>SolverMethod</code>):</p>
<ul>
{methods}</ul>
<p>The default is an exponential Rosenbrock method with step-size control to the relative tolerance
<code>solver.tolerance</code> (default 1e-9; a tighter tolerance from fmi2SetupExperiment wins): exprb54s4
(Luan &amp; Ostermann 2014; order 5, stiff order 4, embedded fourth-order error estimate) below 1e-7, and the
one stage cheaper exprb43 (Hochbruck, Ostermann &amp; Schweitzer 2009; order 4) from 1e-7 up. It uses the exact
drag Jacobian, solves the linear part exactly and is therefore stable for any communication step, including
steps of 10<sup>9</sup> particle relaxation times. The fixed-step methods take <code>solver.step</code> (0: one
step per communication step); an explicit one whose step would exceed its stability limit sub-steps
automatically when <code>solver.step</code> is 0, and returns fmi2Discard with the limit in the log when the
user fixed the step. Each communication step ends exactly on the communication point; <code>solver.steps</code>
reports the internal steps it took.</p>
<h2>Variables</h2>
<table>
<tr><th>name</th><th>value reference</th><th>kind</th><th>unit</th><th>start</th><th>description</th></tr>
{rows}</table>
</body>
</html>
"#,
        guid = description.guid,
        name = escape(&layout.name),
        summary = escape(&layout.description),
        methods = crate::solver::MethodKind::ALL
            .iter()
            .map(|m| format!("<li><code>{}</code> ({}): {}</li>\n", m.name(), *m as u32, escape(m.description())))
            .collect::<String>(),
        version = env!("CARGO_PKG_VERSION"),
    )
}
