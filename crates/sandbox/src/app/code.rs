//! The Code tab: the Rust of the open demo, as embedded in the demos crate at build time,
//! with the book's chapter and the listing's class name.

use eframe::egui;
use kinetica_demos::DemoEntry;
use kinetica_demos::source::source_of;

/// Shows the code of `entry`.
pub fn show(ui: &mut egui::Ui, entry: &DemoEntry) {
    let info = entry.info;
    ui.heading(format!("{} — chapter {}", info.name, info.chapter));
    let Some(src) = source_of(info.id) else {
        ui.label(format!("no source recorded for {}", info.id));
        return;
    };
    ui.label(format!(
        "The book's listing: class {}. Here: `{}` in kinetica-demos {}.",
        info.name, src.type_name, src.file
    ));
    if let Some(base) = entry.variant_of {
        ui.label(format!(
            "A variant: the code of {} ({}) with other constants.",
            base.name, base.id
        ));
    }
    ui.horizontal(|ui| {
        if ui.button("Copy").clicked() {
            ui.ctx().copy_text(src.code.clone());
        }
        ui.weak(format!("{} lines", src.code.lines().count()));
    });
    ui.separator();
    egui::ScrollArea::both().auto_shrink([false, false]).show(ui, |ui| {
        // Unwrapped, as in an editor: long lines scroll sideways.
        ui.add(egui::Label::new(egui::RichText::new(&src.code).monospace()).extend());
    });
}
