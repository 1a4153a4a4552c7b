//! Router tests of the server.
