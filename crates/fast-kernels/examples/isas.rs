//! Prints the instruction sets this CPU can run, widest first, one a line
//! (the values `MVPM_ISA` accepts here): `.ci/run` tests each in turn.

fn main() {
    for isa in fast_kernels::Isa::available() {
        println!("{isa}");
    }
}
