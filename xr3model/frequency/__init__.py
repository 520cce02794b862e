"""The craft in waves, in the frequency domain (ch. V, VI): wave forcing, the batched response, irregular-sea statistics, habitability, the sea-trial reduction."""
