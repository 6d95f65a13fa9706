; A one-action¤ºomain for ;;;;;;;;;;;;;;;;;;;;;;;;;;;;;;;;;;;;;;;;
the tasks ]w