#!/usr/bin/python3
"""The console in headless Chromium (Selenium, Debian's chromium and
chromium-driver): type the paper's sentences with the keyboard, answer the
robot's questions, plan, execute with faults, and check what the page shows;
screenshots are kept in ARTEFACT_DIR.

    serve_browser.py BASE_URL EXAMPLE_DIR ARTEFACT_DIR
"""
import os
import sys
import time

from selenium import webdriver
from selenium.webdriver.chrome.options import Options
from selenium.webdriver.chrome.service import Service
from selenium.webdriver.common.by import By
from selenium.webdriver.common.keys import Keys
from selenium.webdriver.support.ui import WebDriverWait

base, example, artefacts = sys.argv[1], sys.argv[2], sys.argv[3]
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from checks import check, finish  # noqa: E402


opts = Options()
for a in ("--headless=new", "--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage", "--window-size=1366,900",
          "--user-data-dir=" + os.path.join(artefacts, "chromium-profile")):
    opts.add_argument(a)
opts.binary_location = "/usr/bin/chromium"
driver = webdriver.Chrome(service=Service("/usr/bin/chromedriver"), options=opts)
wait = WebDriverWait(driver, 60)
try:
    driver.get(base + "/")
    check("the page loads", "atomplan" in driver.title)
    box = driver.find_element(By.ID, "sentence")
    check("the input has the focus", driver.switch_to.active_element == box)

    def type_line(text):
        box = driver.find_element(By.ID, "sentence")
        box.send_keys(text)
        box.send_keys(Keys.ENTER)

    def conversation():
        return [li.text for li in driver.find_elements(By.CSS_SELECTOR, "#conversation li")]

    # The camera's view first: what it sees is on the page before any question.
    wait.until(lambda d: "I see" in d.find_element(By.ID, "seen").text)
    check("the page shows what the camera sees", "SnapRing1" in driver.find_element(By.ID, "seen").text)
    wait.until(lambda d: len(d.find_elements(By.CSS_SELECTOR, "#tags .tag")) >= 3)
    names = [t.text for t in driver.find_elements(By.CSS_SELECTOR, "#tags .tag span")]
    check("each tag seen is outlined and named on the image", "SnapRing1" in names and "BearingSleeve1" in names, names)
    driver.save_screenshot(os.path.join(artefacts, "console-start.png"))
    type_line("The workbench is a fixed-object.")
    wait.until(lambda d: any("Noted" in t for t in conversation()))
    type_line("Flurble the wug.")
    wait.until(lambda d: any("did not understand" in t for t in conversation()))
    check("a sentence not understood is answered", True)
    goal = " ".join("Put " + s.strip().replace(" is on ", " on ") + "." for s in
                    open(os.path.join(example, "goal.txt")).read().split(".") if s.strip())
    type_line(goal)
    wait.until(lambda d: len(d.find_elements(By.CSS_SELECTOR, "#goal li")) == 5)
    check("the goal is shown", len(driver.find_elements(By.CSS_SELECTOR, "#goal li")) == 5)
    # Execute with the keyboard: Tab to the button, Enter.
    driver.find_element(By.ID, "execute").send_keys(Keys.ENTER)
    answers = [s.strip() + "." for s in open(os.path.join(example, "answers.txt")).read().split(".") if s.strip()]
    answered = 0
    end = time.time() + 180
    while time.time() < end:
        outcome = driver.find_element(By.ID, "outcome").text
        if "reached" in outcome:
            break
        questions = driver.find_elements(By.CSS_SELECTOR, "#conversation li.question")
        if len(questions) > answered:
            q = questions[answered].text
            name = q.replace("Where is ", "").replace("What is under ", "").rstrip("?")
            if answered == 0 and name == "SnapRing2":  # first an answer the camera contradicts
                type_line("SnapRing2 is in the RedBin. SnapRing1 is on the workbench.")
            else:
                type_line(next((a for a in answers if name in a), "I do not know."))
            answered += 1
        time.sleep(0.1)
    driver.save_screenshot(os.path.join(artefacts, "console-after-run.png"))
    outcome = driver.find_element(By.ID, "outcome").text
    check("the page says the goal was reached", "The goal was reached" in outcome, outcome)
    check("the robot's questions came as questions in the conversation", answered >= 1, conversation()[-10:])
    said = conversation()
    check("an answer the camera contradicts is answered",
          any("I see SnapRing1 stacked in the RedBin, not on the workbench" in t for t in said), said[:16])
    asked = [li.text for li in driver.find_elements(By.CSS_SELECTOR, "#conversation li.question")]
    check("a question the answer did not settle is asked again", sum("Where is SnapRing2?" in t for t in asked) >= 2, asked)
    run = [li.text for li in driver.find_elements(By.CSS_SELECTOR, "#run li")]
    check("the execution is shown step by step", any(t.startswith("✓ done") for t in run) and any(t.startswith("▶") for t in run), run[:8])
    check("faults and replans are visible", any(t.startswith("✗") for t in run) and bool(driver.find_elements(By.CSS_SELECTOR, "#run li.replan")), run[:20])
    wait.until(lambda d: len(d.find_elements(By.CSS_SELECTOR, "#storyboard figure")) >= 2)
    frames = driver.find_elements(By.CSS_SELECTOR, "#storyboard figure")
    check("the storyboard: a frame for the start and after each step", len(frames) >= 10 and "the start" in frames[0].text
          and bool(driver.find_elements(By.CSS_SELECTOR, "#storyboard figure.failed")), [f.text for f in frames[:4]])
    check("the side view is drawn", driver.execute_script("const i = document.getElementById('sideview'); return i.complete && i.naturalWidth > 0;"))
    facts = [li.text for li in driver.find_elements(By.CSS_SELECTOR, "#facts li")]
    check("the belief after the run is the tower", "on(SnapRing2, BearingSleeve2)" in facts, facts)
    label = driver.find_element(By.ID, "sentence-label").text
    check("no question is open after the run", label == "Say something to the robot", label)
    type_line("Where is SnapRing2?")
    wait.until(lambda d: any("BearingSleeve2" in t for t in conversation()[-1:]))
    check("a question after the run is answered from the new belief", True)
    driver.save_screenshot(os.path.join(artefacts, "console-end.png"))
finally:
    driver.quit()
finish()
