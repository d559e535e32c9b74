"""Scripts: supporting functions started and stopped with their skill."""
