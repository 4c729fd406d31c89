"""Units and dimensions: the dimension algebra and the consistency check of every derived equation."""
