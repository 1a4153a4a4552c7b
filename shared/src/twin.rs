//! The digital twin: simulated perception and viewpoint search (in progress).
