//! The FMI 2.0 Co-Simulation layer: the only place that sees raw pointers.
