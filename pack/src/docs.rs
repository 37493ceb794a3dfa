//! `documentation/index.html`: the model's description and a table of every variable, generated
//! from the model-description table, plus an optional hand-written fragment from the FMU crate
//! (`fmus/<crate>/documentation/fragment.html`, inserted as is).

use crate::PackError;
use fmi2_md::{ModelDescription, Value};
use quick_xml::events::{BytesDecl, BytesEnd, BytesStart, BytesText, Event};
use quick_xml::Writer;

struct Html {
    w: Writer<Vec<u8>>,
}

impl Html {
    fn ev(&mut self, e: Event<'_>) -> Result<(), PackError> {
        self.w
            .write_event(e)
            .map_err(|e| PackError::Xml(e.to_string()))
    }
    fn open(&mut self, tag: &str) -> Result<(), PackError> {
        self.ev(Event::Start(BytesStart::new(tag)))
    }
    fn close(&mut self, tag: &str) -> Result<(), PackError> {
        self.ev(Event::End(BytesEnd::new(tag)))
    }
    fn text_in(&mut self, tag: &str, text: &str) -> Result<(), PackError> {
        self.open(tag)?;
        self.ev(Event::Text(BytesText::new(text)))?;
        self.close(tag)
    }
}

/// Display text of an optional value.
fn show(v: Option<&Value>) -> String {
    v.map(ToString::to_string).unwrap_or_default()
}

/// The complete page.
///
/// # Errors
/// [`PackError::Xml`] on a writer failure.
pub fn index_html(
    md: &ModelDescription,
    fragment: Option<&str>,
    version: crate::fmu::FmiVersion,
) -> Result<String, PackError> {
    let mut h = Html {
        w: Writer::new_with_indent(Vec::new(), b' ', 1),
    };
    h.ev(Event::Decl(BytesDecl::new("1.0", Some("UTF-8"), None)))?;
    let mut html = BytesStart::new("html");
    html.push_attribute(("xmlns", "http://www.w3.org/1999/xhtml"));
    html.push_attribute(("lang", "en"));
    h.ev(Event::Start(html))?;
    h.open("head")?;
    let mut meta = BytesStart::new("meta");
    meta.push_attribute(("charset", "utf-8"));
    h.ev(Event::Empty(meta))?;
    h.text_in("title", &md.model.model_name)?;
    h.text_in(
        "style",
        "body{font-family:sans-serif;margin:2em}table{border-collapse:collapse}\
         td,th{border:1px solid #999;padding:2px 6px;text-align:left}",
    )?;
    h.close("head")?;
    h.open("body")?;
    h.text_in("h1", &md.model.model_name)?;
    h.text_in("p", &md.model.description)?;
    let mut facts = vec![
        format!("modelIdentifier: {}", md.model.model_identifier),
        format!("GUID: {}", md.guid),
        format!(
            "FMI {} Co-Simulation, binaries/{}",
            version.number(),
            version.platform()
        ),
    ];
    if let Some(v) = &md.model.version {
        facts.push(format!("version: {v}"));
    }
    if let Some(x) = &md.default_experiment {
        facts.push(format!(
            "default experiment: start {} s, stop {} s, step {} s",
            x.start_time.unwrap_or(0.0),
            x.stop_time.map_or("-".into(), |v| v.to_string()),
            x.step_size.map_or("-".into(), |v| v.to_string())
        ));
    }
    h.open("ul")?;
    for f in &facts {
        h.text_in("li", f)?;
    }
    h.close("ul")?;

    if let Some(fragment) = fragment {
        let mut div = BytesStart::new("div");
        div.push_attribute(("class", "notes"));
        h.ev(Event::Start(div))?;
        // Hand-written markup from the FMU crate, reviewed with it; written unescaped on purpose.
        h.ev(Event::Text(BytesText::from_escaped(fragment)))?;
        h.close("div")?;
    }

    h.text_in("h2", "Variables")?;
    h.open("table")?;
    h.open("tr")?;
    for c in [
        "name",
        "type",
        "causality",
        "variability",
        "unit",
        "display unit",
        "start",
        "min",
        "max",
        "description",
    ] {
        h.text_in("th", c)?;
    }
    h.close("tr")?;
    for v in &md.variables {
        h.open("tr")?;
        let cells = [
            v.name.clone(),
            v.ty.as_str().to_owned(),
            v.causality.as_str().to_owned(),
            v.variability.as_str().to_owned(),
            v.unit.clone().unwrap_or_default(),
            v.display_unit.clone().unwrap_or_default(),
            show(v.start.as_ref()),
            show(v.min.as_ref()),
            show(v.max.as_ref()),
            v.description.clone(),
        ];
        for c in &cells {
            h.text_in("td", c)?;
        }
        h.close("tr")?;
    }
    h.close("table")?;

    if !md.model.log_categories.is_empty() {
        h.text_in("h2", "Log categories")?;
        h.open("ul")?;
        for c in &md.model.log_categories {
            h.text_in("li", &format!("{}: {}", c.name, c.description))?;
        }
        h.close("ul")?;
    }
    h.close("body")?;
    h.close("html")?;
    String::from_utf8(h.w.into_inner()).map_err(|e| PackError::Xml(e.to_string()))
}
