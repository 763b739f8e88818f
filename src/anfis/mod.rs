//! The ANFIS engine: membership functions, model, hybrid learning, file formats.
