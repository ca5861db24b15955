"""Reading and writing files: the one JSON reader and the one atomic output writer."""
