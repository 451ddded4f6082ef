//! Rotary-vibration test bench and ADC plan (paper, second half).
