"""The numpy reference implementations the compiled or optimised code of production modules is
tested against (tests/, bench/): kept out of the modules the stages import."""
