"""Reading YAML configuration and problem files into typed values, with located errors."""
