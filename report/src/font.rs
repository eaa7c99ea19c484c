//! The font of every plot: embedded (DejaVu Sans), so that plots render the same on any machine, with no
//! system fonts.

use plotters::style::FontStyle;
use std::sync::Once;

/// Registers the embedded font as plotters' "sans-serif", once per process.
pub fn register_font() {
    static ONCE: Once = Once::new();
    ONCE.call_once(|| {
        let _ = plotters::style::register_font("sans-serif", FontStyle::Normal, dejavu::sans::regular());
    });
}
