//! Prints the Markdown variable table of each model (pasted into README.md; a test checks it is current).

fn main() {
    for (_, info) in agv_fmu::models::all() {
        println!("### {}\n\n{}", info.name, agv_fmi::description::markdown_table(info));
    }
}
