"""What many tests share and none owns: the shipped scenes by name (scenes.py) and one
way to run the site's JavaScript under Node (node.py)."""
