#include <QLabel>
#include <QtTest/QtTest>

#include "editor/app/main_window.hpp"

class TestMainWindow : public QObject {
  Q_OBJECT

 private slots:
  void showsTitleAndPlaceholder() {
    floorcue::editor::MainWindow window;
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QCOMPARE(window.windowTitle(), QString("floorcue-editor"));
    QVERIFY(window.findChild<QLabel*>() != nullptr);
  }
};

QTEST_MAIN(TestMainWindow)
#include "test_main_window.moc"
