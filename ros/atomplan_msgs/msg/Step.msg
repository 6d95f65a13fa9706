# A plan step: an action and its objects, the step as Atomese, and in English
# ("Take SnapRing1 off SnapRing2."; empty where the step has no sentence).
string action
string[] args
string atomese
string english
