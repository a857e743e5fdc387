"""refguard: identity-aware, language-guided robot manipulation."""
__version__ = "0.1.0"
