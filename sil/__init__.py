"""hexsil's simulator: the plant, the XBee link model, firmware backends and the runner."""
