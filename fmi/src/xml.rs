//! The XML writer of the model descriptions and the SSP files: quick-xml, with the few shapes they use.

use quick_xml::events::{BytesDecl, BytesEnd, BytesStart, BytesText, Event};
use quick_xml::Writer;

/// An XML document written with quick-xml, indented by two spaces; quick-xml escapes the attribute values.
pub struct Document(Writer<Vec<u8>>);

impl Document {
    /// A document with its XML declaration.
    pub fn new() -> Self {
        let mut writer = Writer::new_with_indent(Vec::new(), b' ', 2);
        writer.write_event(Event::Decl(BytesDecl::new("1.0", Some("UTF-8"), None))).expect("writes to memory");
        Document(writer)
    }

    fn element<'a>(name: &'a str, attributes: &[(&'a str, &'a str)]) -> BytesStart<'a> {
        BytesStart::new(name).with_attributes(attributes.iter().copied())
    }

    /// `<name attributes/>`.
    pub fn empty(&mut self, name: &str, attributes: &[(&str, &str)]) {
        self.0.write_event(Event::Empty(Self::element(name, attributes))).expect("writes to memory");
    }

    /// `<name attributes>`, closed by [`Document::close`].
    pub fn open(&mut self, name: &str, attributes: &[(&str, &str)]) {
        self.0.write_event(Event::Start(Self::element(name, attributes))).expect("writes to memory");
    }

    /// `</name>`.
    pub fn close(&mut self, name: &str) {
        self.0.write_event(Event::End(BytesEnd::new(name))).expect("writes to memory");
    }

    /// `<name>text</name>`, the text escaped.
    pub fn text_element(&mut self, name: &str, text: &str) {
        self.open(name, &[]);
        self.0.write_event(Event::Text(BytesText::new(text))).expect("writes to memory");
        self.close(name);
    }

    /// `<!--text-->`.
    pub fn comment(&mut self, text: &str) {
        self.0.write_event(Event::Comment(BytesText::new(text))).expect("writes to memory");
    }

    /// The text, ending with a newline.
    pub fn finish(self) -> String {
        let mut text = String::from_utf8(self.0.into_inner()).expect("quick-xml writes UTF-8");
        text.push('\n');
        text
    }
}

impl Default for Document {
    fn default() -> Self {
        Self::new()
    }
}
